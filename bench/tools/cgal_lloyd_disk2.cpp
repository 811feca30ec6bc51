// CGAL's side of bench/compare_disk2.py (issue 12: "2D disk with 10^4
// points, --best: min angle >= 30 degrees; CGAL's Lloyd on its own
// boundary: 34.4"): what a CGAL user does to mesh the unit disk with about N
// vertices of good quality. CGAL's Delaunay mesher (Mesh_2) refines a
// constrained Delaunay triangulation of a 64-gon inscribed in the unit
// circle, placing its own vertices (on the boundary too: it splits
// encroached segments), with the shape bound 0.125 (about 20.7 degrees) and
// an edge-length bound chosen for N vertices; then lloyd_optimize_mesh_2
// moves the interior vertices (100 iterations). Unlike vdt, CGAL chooses
// where the vertices are, boundary included: that is its advantage.
//
// usage: cgal_lloyd_disk2 N [ITERATIONS]
// prints one line: vertices, triangles, min angle, % of triangles with an
// angle below 30, seconds of refinement and of Lloyd.
//
// Not part of the CMake build: the script compiles it on first use with
//   g++ -O2 -std=c++17 -DNDEBUG bench/tools/cgal_lloyd_disk2.cpp -o build/cgal_lloyd_disk2 -lgmp -lmpfr
#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_mesh_face_base_2.h>
#include <CGAL/Delaunay_mesh_size_criteria_2.h>
#include <CGAL/Delaunay_mesh_vertex_base_2.h>
#include <CGAL/Delaunay_mesher_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/lloyd_optimize_mesh_2.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Delaunay_mesh_vertex_base_2<K>;
using Fb = CGAL::Delaunay_mesh_face_base_2<K>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using CDT = CGAL::Constrained_Delaunay_triangulation_2<K, Tds>;
using Criteria = CGAL::Delaunay_mesh_size_criteria_2<CDT>;
using Mesher = CGAL::Delaunay_mesher_2<CDT, Criteria>;

namespace {

constexpr double kPi = 3.14159265358979323846;

void disk(CDT& cdt) {
  cdt.clear();
  const int m = 64;
  std::vector<CDT::Vertex_handle> v;
  for (int i = 0; i < m; ++i)
    v.push_back(cdt.insert(K::Point_2(std::cos(2 * kPi * i / m), std::sin(2 * kPi * i / m))));
  for (int i = 0; i < m; ++i)
    cdt.insert_constraint(v[std::size_t(i)], v[std::size_t((i + 1) % m)]);
}

double seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

} // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: cgal_lloyd_disk2 N [ITERATIONS]\n");
    return 2;
  }
  const double n = std::atof(argv[1]);
  const int iterations = argc > 2 ? std::atoi(argv[2]) : 100;
  // Equilateral triangles of side s: a vertex per (sqrt(3)/2) s^2 of area.
  double size = std::sqrt(2.0 * kPi / (std::sqrt(3.0) * n));
  CDT cdt;
  double refine = 0.0;
  for (int attempt = 0; attempt < 8; ++attempt) { // the size bound for N vertices within 2 %
    disk(cdt);
    const auto start = std::chrono::steady_clock::now();
    CGAL::refine_Delaunay_mesh_2(cdt, Criteria(0.125, size));
    refine = seconds(start);
    const double got = double(cdt.number_of_vertices());
    if (std::abs(got - n) < 0.02 * n)
      break;
    size *= std::sqrt(got / n);
  }
  const auto start = std::chrono::steady_clock::now();
  CGAL::lloyd_optimize_mesh_2(cdt, CGAL::parameters::max_iteration_number = iterations);
  const double lloyd = seconds(start);

  double minAngle = 180.0;
  std::size_t faces = 0, below30 = 0;
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    if (!f->is_in_domain())
      continue;
    ++faces;
    double lowest = 180.0;
    for (int i = 0; i < 3; ++i) {
      const K::Point_2 &a = f->vertex(i)->point(), &b = f->vertex((i + 1) % 3)->point(),
                       &c = f->vertex((i + 2) % 3)->point();
      const double ux = b.x() - a.x(), uy = b.y() - a.y(), wx = c.x() - a.x(), wy = c.y() - a.y();
      lowest = std::min(lowest, std::atan2(std::abs(ux * wy - uy * wx), ux * wx + uy * wy) * 180.0 / kPi);
    }
    minAngle = std::min(minAngle, lowest);
    below30 += lowest < 30.0 ? 1 : 0;
  }
  std::printf("vertices %zu triangles %zu min_angle %.4f below30_pct %.4f refine_s %.3f lloyd_s %.3f\n",
              std::size_t(cdt.number_of_vertices()), faces, minAngle, 100.0 * double(below30) / double(faces),
              refine, lloyd);
  return 0;
}
