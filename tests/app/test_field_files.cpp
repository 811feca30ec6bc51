// vdt among the field's tools: meshes written by Gmsh and TetGen read with
// every tet the right way round, and vdt's own files open in Gmsh, meshio
// and TetGen with positive volumes (the field's orientation). The reference
// tools come from Debian (scripts/setup.sh installs them); the Python side
// is in tests/tools.
#include "cli_test_util.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <random>
#include <string>

using vdt_test::runCommand;
using vdt_test::RunResult;
using vdt_test::runVdt;

namespace {

const std::string kTools = std::string(VDT_TEST_DATA) + "/../tools/";

class FieldFiles : public vdt_test::ScratchDirTest {
protected:
  FieldFiles() : ScratchDirTest("vdt_field_files_") {}

  nlohmann::json evalJson(const std::string& file) const {
    const RunResult r = runVdt("eval " + file + " 2>/dev/null");
    EXPECT_EQ(r.code, 0) << r.out;
    return r.code == 0 ? nlohmann::json::parse(r.out) : nlohmann::json::object();
  }

  // meshio's and Gmsh's view of a file (tests/tools/field_volumes.py).
  nlohmann::json fieldVolumes(const std::string& file) const {
    const RunResult r =
        runCommand("/usr/bin/python3 " + kTools + "field_volumes.py " + file + " 2>/dev/null");
    EXPECT_EQ(r.code, 0) << r.out;
    return r.code == 0 ? nlohmann::json::parse(r.out) : nlohmann::json::object();
  }

  void gmshDomain(const std::string& shape, const std::string& out, const std::string& options = "") const {
    const RunResult r = runCommand("/usr/bin/python3 " + kTools + "gmsh_domain.py " + shape + " " +
                                   path(out) + " " + options);
    ASSERT_EQ(r.code, 0) << r.out;
  }
};

TEST_F(FieldFiles, GmshMeshesReadWithNoTetInverted) {
  for (const char* shape : {"torus", "box-cavity"}) {
    const std::string file = std::string(shape) + ".mesh";
    gmshDomain(shape, file, "--size 0.3");
    const nlohmann::json gmsh = fieldVolumes(path(file));
    ASSERT_EQ(gmsh["gmsh"]["negative"], 0) << "Gmsh's own mesh, as Gmsh sees it";
    const nlohmann::json q = evalJson(path(file));
    EXPECT_EQ(q["simplices"], gmsh["gmsh"]["tets"]) << shape;
    EXPECT_EQ(q["inverted"], 0) << shape;
    EXPECT_GT(q["volume_length_min"].get<double>(), 0.0) << shape;
  }
}

TEST_F(FieldFiles, TetgenMeshesReadWithNoTetInvertedAndDelaunay) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::string node = "400 3 0 0\n";
  for (int i = 0; i < 400; ++i)
    node += std::to_string(i + 1) + " " + std::to_string(u(rng)) + " " + std::to_string(u(rng)) + " " +
            std::to_string(u(rng)) + "\n";
  write("pts.node", node);
  const RunResult tetgen = runCommand("cd " + dir.string() + " && tetgen -Q pts.node");
  ASSERT_EQ(tetgen.code, 0) << tetgen.out;
  // TetGen's Delaunay tetrahedralisation of the points, read the right way round.
  const nlohmann::json q = evalJson(path("pts.1.ele"));
  EXPECT_EQ(q["inverted"], 0);
  EXPECT_TRUE(q["delaunay"].get<bool>());
  EXPECT_EQ(fieldVolumes(path("pts.1.ele"))["meshio"]["tets"], q["simplices"]);
}

TEST_F(FieldFiles, VdtFilesOpenInGmshMeshioAndTetgenWithPositiveVolumes) {
  std::size_t tets = 0;
  for (const char* ext : {".mesh", ".vtk", ".ele"}) { // the same mesh in each
    const std::string file = path(std::string("d") + ext);
    const RunResult r = runVdt("triangulate --random 500 --dim 3 --seed 3 --out " + file);
    ASSERT_EQ(r.code, 0) << r.out;
    if (tets == 0)
      tets = evalJson(file)["simplices"].get<std::size_t>();
    const nlohmann::json v = fieldVolumes(file);
    EXPECT_EQ(v["meshio"]["tets"], tets) << ext;
    EXPECT_EQ(v["meshio"]["negative"], 0) << ext;
    EXPECT_GT(v["meshio"]["min_volume"].get<double>(), 0.0) << ext;
    if (!v["gmsh"].is_null()) {
      EXPECT_EQ(v["gmsh"]["tets"], tets) << ext;
      EXPECT_EQ(v["gmsh"]["negative"], 0) << ext;
    }
  }
  // TetGen reads vdt's .node/.ele pair and finds it consistent.
  const RunResult tetgen = runCommand("cd " + dir.string() + " && tetgen -rC d");
  EXPECT_EQ(tetgen.code, 0) << tetgen.out;
  EXPECT_NE(tetgen.out.find("the mesh appears to be consistent"), std::string::npos) << tetgen.out;
}

TEST_F(FieldFiles, AMeshOfMixedOrientationsIsExit2NamingTheTet) {
  write("m.mesh", "MeshVersionFormatted 2\nDimension 3\nVertices\n5\n0 0 0 0\n1 0 0 0\n0 1 0 0\n0 0 1 0\n"
                  "1 1 1 0\nTetrahedra\n2\n1 2 3 4 0\n2 3 5 4 0\n");
  // Tet 1 has positive volume, tet 2 (on line 13) negative.
  const RunResult r = runVdt("eval " + path("m.mesh"));
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find(path("m.mesh") + ":13: tetrahedron 2 has negative volume"), std::string::npos)
      << r.out;
}

} // namespace
