// Writes valid files of every format the fuzzers read into DIR/<harness>/,
// as seeds beside the hostile corpus of tests/data/corpus: vdt's own writers
// for the formats it writes (so the seeds follow them), by hand for the rest
// (binary PLY, TetGen .node point sets, .poly). Usage: fuzz_seeds DIR
#include "core/base/errors.h"
#include "core/io/mesh_io2.h"
#include "core/io/mesh_io3.h"

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void put(const fs::path& path, const std::string& bytes) {
  fs::create_directories(path.parent_path());
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out)
    throw std::runtime_error("cannot write " + path.string());
}

template <typename T> void append(std::string& s, T v) {
  char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  s.append(b, sizeof(T));
}

std::string binaryPly(bool little) {
  std::string s = std::string("ply\nformat ") + (little ? "binary_little_endian" : "binary_big_endian") +
                  " 1.0\nelement vertex 4\nproperty double x\nproperty double y\nproperty double z\n"
                  "element face 2\nproperty list uchar int vertex_indices\nend_header\n";
  const double xy[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  auto swapIf = [&](std::string bytes) {
    if (!little)
      return std::string(bytes.rbegin(), bytes.rend());
    return bytes;
  };
  for (const auto& p : xy)
    for (double c : {p[0], p[1], 0.0}) {
      std::string b;
      append(b, c);
      s += swapIf(b);
    }
  const std::int32_t faces[2][3] = {{0, 1, 2}, {0, 2, 3}};
  for (const auto& f : faces) {
    s += '\3';
    for (std::int32_t i : f) {
      std::string b;
      append(b, i);
      s += swapIf(b);
    }
  }
  return s;
}

} // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: fuzz_seeds DIR\n");
    return 2;
  }
  const fs::path out = argv[1];
  const fs::path tmp = out / ".tmp";
  try {
    fs::create_directories(tmp);
    put(out / "points_xyz/square2.xyz", "# four points\n0 0\n1 0\n1,1\n0\t1\n0.5 0.5\n");
    put(out / "points_xyz/cube3.xyz", "0 0 0\n1 0 0\n0 1 0\n0 0 1\n1 1 1\n");
    put(out / "points_node/square.node", "5 2 0 0\n1 0 0\n2 1 0\n3 1 1\n4 0 1\n5 0.5 0.5\n");
    put(out / "points_node/cube.node", "# 3D, a marker\n4 3 1 1\n0 0 0 0 0 1\n1 1 0 0 0 1\n2 0 1 0 0 0\n"
                                       "3 0 0 1 2.5 1\n");
    put(out / "poly/square_with_hole.poly",
        "8 2 0 1\n1 0 0 1\n2 3 0 1\n3 3 3 1\n4 0 3 1\n5 1 1 2\n6 2 1 2\n7 2 2 2\n8 1 2 2\n"
        "8 1\n1 1 2 1\n2 2 3 1\n3 3 4 1\n4 4 1 1\n5 5 6 2\n6 6 7 2\n7 7 8 2\n8 8 5 2\n"
        "1\n1 1.5 1.5\n1\n1 0.5 0.5 7 0.1\n");
    put(out / "poly/points_in_node.poly",
        std::string("0 2 0 0\n3 0\n0 0 1\n1 1 2\n2 2 0\n0\n") + '\0' + "3 2 0 0\n0 0 0\n1 1 0\n2 0 1\n");

    // 2D: a handwritten OFF read and written in every 2D format.
    put(tmp / "square.off", "OFF\n5 4 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0.5 0.5 0\n"
                            "3 0 1 4\n3 1 2 4\n3 2 3 4\n3 3 0 4\n");
    const vdt::Mesh2 mesh2 = vdt::readMesh2((tmp / "square.off").string());
    for (const char* ext : {"off", "obj", "ply"}) {
      const fs::path p = tmp / (std::string("square.") + ext);
      vdt::writeMesh2(p.string(), mesh2);
      put(out / (std::string("mesh2_") + ext) / p.filename(), slurp(p));
    }
    put(out / "mesh2_ply/square_le.ply", binaryPly(true));
    put(out / "mesh2_ply/square_be.ply", binaryPly(false));

    // 3D: two tets on a face, with regions and tagged faces.
    vdt::TetMesh mesh3;
    mesh3.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}};
    mesh3.tets = {{0, 1, 2, 3}, {1, 2, 3, 4}};
    mesh3.region = {1, 2};
    vdt::writeMesh3((tmp / "two.mesh").string(), mesh3);
    put(out / "mesh3_mesh/two.mesh", slurp(tmp / "two.mesh"));
    vdt::writeMesh3((tmp / "two.ele").string(), mesh3);
    put(out / "mesh3_ele/two.ele", slurp(tmp / "two.ele") + '\0' + slurp(tmp / "two.node"));

    using V = vdt::MshOptions::Version;
    for (V version : {V::V41, V::V22})
      for (bool binary : {false, true}) {
        const vdt::MshOptions options{version, binary};
        const std::string tag = std::string(version == V::V41 ? "41" : "22") + (binary ? "_bin" : "_ascii");
        const fs::path p2 = tmp / ("square_" + tag + ".msh");
        const fs::path p3 = tmp / ("two_" + tag + ".msh");
        vdt::writeMesh2(p2.string(), mesh2, options);
        vdt::writeMesh3(p3.string(), mesh3, nullptr, options);
        put(out / "mesh2_msh" / p2.filename(), slurp(p2));
        put(out / "mesh3_msh" / p3.filename(), slurp(p3));
        if (binary) {
          put(out / "gmsh_binary" / p2.filename(), slurp(p2));
          put(out / "gmsh_binary" / p3.filename(), slurp(p3));
        }
      }
    fs::remove_all(tmp);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz_seeds: %s\n", e.what());
    return 1;
  }
  return 0;
}
