#pragma once
// The test meshes, file helpers and the fixture of the 3D mesh file tests
// (test_mesh_io3.cpp and test_mesh_io3_orientation.cpp).
#include "core/base/errors.h"
#include "core/exact/predicates.h"
#include "core/io/mesh_io3.h"

#include "temp_dir_test.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace vdt::testing::mesh_io3 {

namespace fs = std::filesystem;

inline std::uint64_t bits(double v) {
  return std::bit_cast<std::uint64_t>(v);
}

// A TetMesh holds its tets in vdt's orientation (orient3d > 0); the test
// meshes are built by hand and turned so.
inline TetMesh inVdtOrientation(TetMesh m) {
  for (auto& t : m.tets)
    if (vdt::predicates::orient3d(m.points[t[0]], m.points[t[1]], m.points[t[2]], m.points[t[3]]) < 0)
      std::swap(t[2], t[3]);
  return m;
}

// Coordinates whose exact text needs up to 17 digits, extreme exponents, a
// subnormal and a negative zero.
inline TetMesh awkwardMesh() {
  TetMesh m;
  m.points = {{0.1, 1.0 / 3.0, -0.0},
              {1e-300, -3.5e200, 2.0 / 3.0},
              {0.7, 0.12345678901234568, 1.0 + 1e-15},
              {-1.0 / 7.0, 4.9406564584124654e-324, 1e300},
              {5.0, -2.5e-310, 0.3},
              {123456789.125, -0.2, 1e-7}};
  m.tets = {{0, 1, 2, 3}, {1, 2, 3, 4}, {5, 4, 3, 2}};
  return inVdtOrientation(m);
}

// The unit cube cut into the 6 Kuhn tets around the diagonal 0-7; vertex
// i has coordinates (i&1, i>>1&1, i>>2&1). Its boundary is the 12 triangles
// of the cube's faces.
inline TetMesh kuhnCube() {
  TetMesh m;
  for (int i = 0; i < 8; ++i)
    m.points.emplace_back(i & 1, (i >> 1) & 1, (i >> 2) & 1);
  const int paths[6][2] = {{1, 3}, {1, 5}, {2, 3}, {2, 6}, {4, 5}, {4, 6}};
  for (const auto& p : paths)
    m.tets.push_back({0, static_cast<std::uint32_t>(p[0]), static_cast<std::uint32_t>(p[1]), 7});
  return inVdtOrientation(m);
}

// c^3 unit cells, each cut into Kuhn tets (a conforming mesh of [0,c]^3).
inline TetMesh kuhnGrid(std::uint32_t c) {
  TetMesh m;
  const std::uint32_t v = c + 1;
  for (std::uint32_t z = 0; z < v; ++z)
    for (std::uint32_t y = 0; y < v; ++y)
      for (std::uint32_t x = 0; x < v; ++x)
        m.points.emplace_back(x, y, z);
  const TetMesh cell = kuhnCube();
  for (std::uint32_t z = 0; z < c; ++z)
    for (std::uint32_t y = 0; y < c; ++y)
      for (std::uint32_t x = 0; x < c; ++x)
        for (auto t : cell.tets) {
          for (auto& i : t)
            i = ((z + (i >> 2 & 1)) * v + y + (i >> 1 & 1)) * v + x + (i & 1);
          m.tets.push_back(t);
        }
  return m;
}

inline void expectSameMesh(const TetMesh& expected, const TetMesh& actual) {
  ASSERT_EQ(expected.points.size(), actual.points.size());
  for (std::size_t i = 0; i < expected.points.size(); ++i)
    for (int k = 0; k < 3; ++k)
      EXPECT_EQ(bits(expected.points[i][k]), bits(actual.points[i][k]))
          << "vertex " << i << " coordinate " << k;
  EXPECT_EQ(expected.tets, actual.tets);
  EXPECT_TRUE(actual.boundary.empty()); // readers leave the flags to the program
}

inline std::vector<std::string> tokens(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> out;
  for (std::string t; in >> t;)
    out.push_back(t);
  return out;
}

inline std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);)
    out.push_back(l);
  return out;
}

using Face = std::array<std::uint32_t, 3>;

// Computed here independently of the writer: faces with a use count of one.
inline std::set<Face> facesUsedOnce(const TetMesh& m) {
  std::map<Face, int> uses;
  for (const auto& t : m.tets)
    for (int skip = 0; skip < 4; ++skip) {
      Face f{};
      int k = 0;
      for (int i = 0; i < 4; ++i)
        if (i != skip)
          f[static_cast<std::size_t>(k++)] = t[static_cast<std::size_t>(i)];
      std::sort(f.begin(), f.end());
      ++uses[f];
    }
  std::set<Face> once;
  for (const auto& [f, n] : uses)
    if (n == 1)
      once.insert(f);
  return once;
}

struct MeditSection {
  long count = -1;
  std::vector<std::vector<std::string>> records;
};

// A minimal reader of the writer's layout (keyword line, count line, records).
inline std::map<std::string, MeditSection> meditSections(const std::string& text) {
  std::map<std::string, MeditSection> sections;
  const std::vector<std::string> ls = lines(text);
  for (std::size_t i = 0; i < ls.size(); ++i) {
    const auto t = tokens(ls[i]);
    if (t.size() == 1 && (t[0] == "Vertices" || t[0] == "Triangles" || t[0] == "Tetrahedra")) {
      MeditSection& s = sections[t[0]];
      s.count = std::stol(ls.at(i + 1));
      for (long r = 0; r < s.count; ++r)
        s.records.push_back(tokens(ls.at(i + 2 + static_cast<std::size_t>(r))));
    }
  }
  return sections;
}

inline glm::dvec3 cross(const glm::dvec3& a, const glm::dvec3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

inline double dot(const glm::dvec3& a, const glm::dvec3& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}

class MeshIo3 : public vdt::testing::TempDirTest {
protected:
  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  // The InputError message for reading `target` after writing the files.
  std::string errorOf(const std::vector<std::pair<std::string, std::string>>& files,
                      const std::string& target) {
    for (const auto& [name, content] : files)
      write(name, content);
    try {
      vdt::readMesh3(path(target));
    } catch (const InputError& e) {
      return e.what();
    }
    ADD_FAILURE() << "no InputError for " << target;
    return {};
  }

  void expectErrorAt(const std::vector<std::pair<std::string, std::string>>& files,
                     const std::string& fileName, long line, const std::string& words,
                     const std::string& target = "") {
    const std::string msg = errorOf(files, target.empty() ? fileName : target);
    const std::string where = path(fileName) + ":" + std::to_string(line) + ": ";
    EXPECT_NE(msg.find(where), std::string::npos) << "expected '" << where << "' in: " << msg;
    EXPECT_NE(msg.find(words), std::string::npos) << "expected '" << words << "' in: " << msg;
  }
};

} // namespace vdt::testing::mesh_io3
