// CGAL's ODT optimiser on a cube mesh, for bench/race_odt.py (issue 14:
// "optimisation to convergence of cube 10^4 in less time than CGAL's
// odt_optimize_mesh_3 on a 10^4-vertex cube mesh, from the same run").
//
// usage: cgal_odt_cube CELL_SIZE RAW.mesh OPTIMISED.mesh
//
// Meshes the cube [-1, 1]^3 (an implicit domain) with Mesh_3, no
// optimisers, writes it (RAW, Medit), then runs odt_optimize_mesh_3 with
// CGAL's defaults (until convergence: at most 1 % of the vertices move more
// than 2 % of their local size; no time or iteration limit) and writes the
// result. Prints "VERTICES n", "TETS n" and "ODT_SECONDS s" (the optimiser
// call alone).
//
// Not part of the CMake build: the script compiles it on first use with
//   g++ -O2 -std=c++17 -DNDEBUG bench/tools/cgal_odt_cube.cpp -o build/cgal_odt_cube -lgmp -lmpfr
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Labeled_mesh_domain_3.h>
#include <CGAL/Mesh_complex_3_in_triangulation_3.h>
#include <CGAL/Mesh_criteria_3.h>
#include <CGAL/Mesh_triangulation_3.h>
#include <CGAL/make_mesh_3.h>
#include <CGAL/odt_optimize_mesh_3.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Domain = CGAL::Labeled_mesh_domain_3<K>;
using Tr = CGAL::Mesh_triangulation_3<Domain>::type;
using C3t3 = CGAL::Mesh_complex_3_in_triangulation_3<Tr>;
using Criteria = CGAL::Mesh_criteria_3<Tr>;

double cube(const K::Point_3& p) {
  return std::max({std::abs(p.x()), std::abs(p.y()), std::abs(p.z())}) - 1.0;
}

bool write(const C3t3& c3t3, const char* path) {
  std::ofstream out(path);
  c3t3.output_to_medit(out);
  return bool(out);
}

int main(int argc, char** argv) {
  if (argc < 4) {
    std::cerr << "usage: cgal_odt_cube CELL_SIZE RAW.mesh OPTIMISED.mesh\n";
    return 2;
  }
  const double size = std::atof(argv[1]);
  namespace params = CGAL::parameters;
  const Domain domain = Domain::create_implicit_mesh_domain(cube, K::Sphere_3(CGAL::ORIGIN, 4.0),
                                                            params::relative_error_bound = 1e-6);
  const Criteria criteria(params::facet_angle = 25, params::facet_size = size,
                          params::facet_distance = 0.01 * size, params::cell_radius_edge_ratio = 3,
                          params::cell_size = size);
  C3t3 c3t3 = CGAL::make_mesh_3<C3t3>(domain, criteria, params::no_perturb(), params::no_exude(),
                                      params::no_odt(), params::no_lloyd());
  if (!write(c3t3, argv[2])) {
    std::cerr << "cgal_odt_cube: cannot write " << argv[2] << "\n";
    return 1;
  }
  std::cout << "VERTICES " << c3t3.triangulation().number_of_vertices() << "\n";
  std::cout << "TETS " << c3t3.number_of_cells_in_complex() << "\n";
  const auto t = std::chrono::steady_clock::now();
  const CGAL::Mesh_optimization_return_code rc = CGAL::odt_optimize_mesh_3(c3t3, domain);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
  std::cout << "ODT_SECONDS " << s << "\nODT_RESULT " << int(rc) << "\n";
  if (!write(c3t3, argv[3])) {
    std::cerr << "cgal_odt_cube: cannot write " << argv[3] << "\n";
    return 1;
  }
  return 0;
}
