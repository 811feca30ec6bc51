// CGAL's optimiser for a given tetrahedral mesh, for bench/compare_optimisers.py.
//
// usage: cgal_remesh IN.mesh OUT.mesh [ITERATIONS]
//
// Reads a Medit mesh (Gmsh's .mesh: Vertices, Triangles, Tetrahedra) into a
// CGAL::Tetrahedral_remeshing triangulation and runs
// CGAL::tetrahedral_isotropic_remeshing with the input's mean edge length as
// the target and remesh_boundaries(false): the boundary triangles stay as
// they are, the interior is split, collapsed, flipped and smoothed, so the
// vertex count changes (like Netgen's). Mesh_3's perturb/exude are not used:
// they need CGAL's own domain oracle, not a given mesh. Writes OUT (Medit) and
// prints "CGAL_SECONDS s" for the remeshing call alone.
//
// Not part of the CMake build (bench/CMakeLists.txt builds bench/*.cpp only):
// the script compiles it on first use (~20 s on two cores) with
//   g++ -O2 -std=c++17 -DNDEBUG bench/tools/cgal_remesh.cpp -o build/cgal_remesh -lgmp -lmpfr
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/File_medit.h>
#include <CGAL/Tetrahedral_remeshing/Remeshing_triangulation_3.h>
#include <CGAL/tetrahedral_remeshing.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Remeshing_triangulation = CGAL::Tetrahedral_remeshing::Remeshing_triangulation_3<K>;

int main(int argc, char** argv) {
  if (argc < 3) {
    std::cerr << "usage: cgal_remesh IN.mesh OUT.mesh [ITERATIONS]\n";
    return 2;
  }
  const int iterations = argc > 3 ? std::atoi(argv[3]) : 3;
  Remeshing_triangulation tr;
  std::ifstream in(argv[1]);
  if (!in || !CGAL::IO::read_MEDIT(in, tr)) {
    std::cerr << "cgal_remesh: cannot read " << argv[1] << "\n";
    return 1;
  }
  double sum = 0;
  std::size_t n = 0;
  for (auto e = tr.finite_edges_begin(); e != tr.finite_edges_end(); ++e) {
    sum += std::sqrt(CGAL::to_double(tr.segment(*e).squared_length()));
    ++n;
  }
  const double target = sum / static_cast<double>(n);
  const auto t0 = std::chrono::steady_clock::now();
  CGAL::tetrahedral_isotropic_remeshing(
      tr, target, CGAL::parameters::remesh_boundaries(false).number_of_iterations(iterations));
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::ofstream out(argv[2]);
  out.precision(17);
  CGAL::IO::write_MEDIT(out, tr);
  std::cout << "CGAL_TARGET " << target << "\nCGAL_SECONDS " << seconds << "\n";
  return out ? 0 : 1;
}
