// CGAL's side of bench/whole_process2.py (issue 14: "2D Delaunay of 10^6
// points <= 1.0x CGAL's, build alone and whole process"): the program a CGAL
// user would write for what `vdt triangulate --in POINTS.xyz --out MESH.off`
// does, with I/O as fast as vdt's, so that the comparison is of the whole
// process and not of iostreams.
//
// usage: cgal_triangulate2 POINTS.xyz MESH.off
//
// Reads "x y [z]" lines (z ignored; '#' comments), builds the Delaunay
// triangulation with CGAL's Delaunay_triangulation_2 (exact predicates,
// inexact constructions; the range insert spatially sorts), numbering the
// vertices in input order, and writes OFF with the shortest text that reads
// back to each double (std::to_chars, as vdt writes). Duplicates are merged
// by CGAL, which keeps one of them (the benchmark's random points have none).
//
// Not part of the CMake build: the script compiles it on first use with
//   g++ -O2 -std=c++17 -DNDEBUG bench/tools/cgal_triangulate2.cpp -o build/cgal_triangulate2 -lgmp -lmpfr
#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>
#include <utility>
#include <vector>

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Triangulation_vertex_base_with_info_2<unsigned, K>;
using Tds = CGAL::Triangulation_data_structure_2<Vb>;
using Delaunay = CGAL::Delaunay_triangulation_2<K, Tds>;

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: cgal_triangulate2 POINTS.xyz MESH.off\n";
    return 2;
  }
  std::ifstream in(argv[1], std::ios::binary);
  if (!in) {
    std::cerr << "cannot read " << argv[1] << "\n";
    return 2;
  }
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::vector<std::pair<K::Point_2, unsigned>> points;
  const char* p = text.data();
  const char* end = p + text.size();
  while (p < end) {
    const char* line = p;
    while (p < end && *p != '\n')
      ++p;
    const char* lineEnd = p;
    if (p < end)
      ++p;
    while (line < lineEnd && (*line == ' ' || *line == '\t'))
      ++line;
    if (line == lineEnd || *line == '#')
      continue;
    double xy[2];
    const char* q = line;
    for (double& c : xy) {
      while (q < lineEnd && (*q == ' ' || *q == '\t'))
        ++q;
      const auto r = std::from_chars(q, lineEnd, c);
      if (r.ec != std::errc()) {
        std::cerr << argv[1] << ": not a point: " << std::string(line, lineEnd) << "\n";
        return 2;
      }
      q = r.ptr;
    }
    points.push_back({K::Point_2(xy[0], xy[1]), unsigned(points.size())});
  }

  Delaunay dt;
  dt.insert(points.begin(), points.end());

  // The vertices kept, in input order, renumbered without the duplicates.
  std::vector<Delaunay::Vertex_handle> byInput(points.size());
  for (auto v : dt.finite_vertex_handles())
    byInput[v->info()] = v;
  std::vector<unsigned> number(points.size(), 0);
  std::size_t kept = 0;
  for (std::size_t i = 0; i < byInput.size(); ++i)
    if (byInput[i] != Delaunay::Vertex_handle())
      number[i] = unsigned(kept++);

  std::string out;
  out.reserve(64 * kept + 32 * dt.number_of_faces());
  out += "OFF\n" + std::to_string(kept) + " " + std::to_string(dt.number_of_faces()) + " 0\n";
  char buf[64];
  auto put = [&](double x) {
    const auto r = std::to_chars(buf, buf + sizeof buf, x);
    out.append(buf, r.ptr);
  };
  for (const auto& v : byInput)
    if (v != Delaunay::Vertex_handle()) {
      put(v->point().x());
      out += ' ';
      put(v->point().y());
      out += " 0\n";
    }
  for (auto f : dt.finite_face_handles()) {
    out += '3';
    for (int i = 0; i < 3; ++i) {
      out += ' ';
      out += std::to_string(number[f->vertex(i)->info()]);
    }
    out += '\n';
  }
  std::FILE* file = std::fopen(argv[2], "wb");
  if (!file || std::fwrite(out.data(), 1, out.size(), file) != out.size() || std::fclose(file) != 0) {
    std::cerr << "cannot write " << argv[2] << "\n";
    return 1;
  }
  std::printf("VERTICES %zu\nTRIANGLES %zu\n", kept, std::size_t(dt.number_of_faces()));
  return 0;
}
