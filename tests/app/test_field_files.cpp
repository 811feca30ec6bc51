// vdt among the field's tools: meshes written by Gmsh and TetGen read with
// every tet the right way round, and vdt's own files open in Gmsh, meshio
// and TetGen with positive volumes (the field's orientation). The reference
// tools come from Debian (scripts/setup.sh installs them); the Python side
// is in tests/tools.
#include "cli_test_util.h"
#include "core/exact/predicates.h"
#include "core/io/mesh_io2.h"
#include "core/io/mesh_io3.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <set>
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

  // Gmsh's and meshio's per-group element counts (tests/tools/msh_groups.py).
  nlohmann::json mshGroups(const std::string& file) const {
    const RunResult r = runCommand("/usr/bin/python3 " + kTools + "msh_groups.py " + file + " 2>/dev/null");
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

const char* const kMshFlavours[][2] = {{"4.1", ""}, {"4.1", "--binary"}, {"2.2", ""}, {"2.2", "--binary"}};

const vdt::MshOptions kMshOptions[] = {{vdt::MshOptions::Version::V41, false},
                                       {vdt::MshOptions::Version::V41, true},
                                       {vdt::MshOptions::Version::V22, false},
                                       {vdt::MshOptions::Version::V22, true}};

// "DIM:TAG" -> element count, as msh_groups.py words it.
nlohmann::json groupsOf(const vdt::TetMesh& m) {
  std::map<std::string, int> n;
  for (std::int32_t r : m.region)
    if (r != 0)
      ++n["3:" + std::to_string(r)];
  for (std::int32_t t : m.faceTag)
    if (t != 0)
      ++n["2:" + std::to_string(t)];
  return nlohmann::json(n);
}

TEST_F(FieldFiles, GmshMshFilesOfEveryFlavourReadToTheSameMesh) {
  for (const char* shape : {"two-regions", "box-cavity"}) {
    SCOPED_TRACE(shape);
    std::vector<vdt::TetMesh> reads;
    for (const auto& f : kMshFlavours) {
      const std::string file = std::string(shape) + "-" + f[0] + f[1] + ".msh";
      gmshDomain(shape, file, std::string("--size 0.3 --msh ") + f[0] + " " + f[1]);
      reads.push_back(vdt::readMesh3(path(file)));
      const nlohmann::json q = evalJson(path(file));
      EXPECT_EQ(q["inverted"], 0) << file;
      EXPECT_EQ(q["simplices"], reads.back().tets.size()) << file;
      // The groups as vdt reads them are the groups Gmsh and meshio see.
      const nlohmann::json g = mshGroups(path(file));
      EXPECT_EQ(g["gmsh"], groupsOf(reads.back())) << file;
      EXPECT_EQ(g["meshio"], groupsOf(reads.back())) << file;
    }
    const vdt::TetMesh& m = reads[0];
    for (std::size_t i = 1; i < reads.size(); ++i) {
      // Gmsh writes ASCII coordinates with 16 significant digits (%.16g),
      // one short of round-tripping: files of one encoding agree bit for
      // bit, ASCII and binary to within that last digit.
      const vdt::TetMesh& same = reads[i % 2 == 0 ? 0 : 1];
      ASSERT_EQ(reads[i].points.size(), m.points.size());
      std::size_t inexact = 0, far = 0;
      for (std::size_t v = 0; v < m.points.size(); ++v)
        for (int k = 0; k < 3; ++k) {
          inexact += reads[i].points[v][k] != same.points[v][k];
          far += std::abs(reads[i].points[v][k] - m.points[v][k]) >
                 1e-15 * std::max(1.0, std::abs(m.points[v][k]));
        }
      EXPECT_EQ(inexact, 0u) << kMshFlavours[i][0] << kMshFlavours[i][1];
      EXPECT_EQ(far, 0u) << kMshFlavours[i][0] << kMshFlavours[i][1];
      EXPECT_EQ(reads[i].tets, m.tets) << kMshFlavours[i][0] << kMshFlavours[i][1];
      EXPECT_EQ(reads[i].region, m.region) << kMshFlavours[i][0] << kMshFlavours[i][1];
      EXPECT_EQ(reads[i].faces, m.faces) << kMshFlavours[i][0] << kMshFlavours[i][1];
      EXPECT_EQ(reads[i].faceTag, m.faceTag) << kMshFlavours[i][0] << kMshFlavours[i][1];
      EXPECT_EQ(reads[i].names, m.names) << kMshFlavours[i][0] << kMshFlavours[i][1];
    }
    const std::set<std::int32_t> regions(m.region.begin(), m.region.end());
    const bool two = std::string(shape) == "two-regions";
    EXPECT_EQ(regions, (two ? std::set<std::int32_t>{1, 2} : std::set<std::int32_t>{1}));
    std::vector<vdt::PhysicalName> names{{2, 100, "boundary"}, {3, 1, "region1"}};
    if (two)
      names.push_back({3, 2, "region2"});
    EXPECT_EQ(m.names, names);
  }
}

TEST_F(FieldFiles, VdtMshFilesOpenInGmshAndMeshioWithPositiveVolumesAndTheirGroups) {
  gmshDomain("two-regions", "in.msh", "--size 0.3");
  const vdt::TetMesh mesh = vdt::readMesh3(path("in.msh"));
  for (std::size_t i = 0; i < std::size(kMshOptions); ++i) {
    const std::string file = path(std::string("out-") + kMshFlavours[i][0] + kMshFlavours[i][1] + ".msh");
    SCOPED_TRACE(file);
    vdt::writeMesh3(file, mesh, nullptr, kMshOptions[i]);
    const nlohmann::json v = fieldVolumes(file);
    EXPECT_EQ(v["meshio"]["tets"], mesh.tets.size());
    EXPECT_EQ(v["meshio"]["negative"], 0);
    EXPECT_EQ(v["gmsh"]["tets"], mesh.tets.size());
    EXPECT_EQ(v["gmsh"]["negative"], 0);
    const nlohmann::json g = mshGroups(file);
    EXPECT_EQ(g["gmsh"], groupsOf(mesh));
    EXPECT_EQ(g["meshio"], groupsOf(mesh));
    EXPECT_EQ(g["names"], (nlohmann::json{{"2:100", "boundary"}, {"3:1", "region1"}, {"3:2", "region2"}}));
  }
}

TEST_F(FieldFiles, GmshPlateWithHolesReadsAsA2DMeshWithThreeBoundaryLoops) {
  for (const auto& f : kMshFlavours) {
    const std::string file = path(std::string("plate-") + f[0] + f[1] + ".msh");
    SCOPED_TRACE(file);
    gmshDomain("plate-holes", file, std::string("--size 0.3 --msh ") + f[0] + " " + f[1]);
    const vdt::Mesh2 m = vdt::readMesh2(file);
    ASSERT_GT(m.n_faces(), 0u);
    for (auto face : m.faces()) {
      std::vector<glm::dvec2> p;
      for (auto v : m.fv_range(face))
        p.push_back(vdt::pos2(m, v));
      EXPECT_EQ(vdt::predicates::orient2d(p[0], p[1], p[2]), 1) << "face " << face.idx();
    }
    // The outer rectangle and the two holes: three closed loops of boundary edges.
    std::set<int> seen;
    int loops = 0, edges = 0;
    for (auto h : m.halfedges()) {
      if (!m.is_boundary(h) || seen.count(h.idx()))
        continue;
      ++loops;
      for (auto g = h; seen.insert(g.idx()).second; g = m.next_halfedge_handle(g))
        ++edges;
    }
    EXPECT_EQ(loops, 3);
    // Euler for a disk with two holes (V - E + F = -1) and 3F + Eb = 2E:
    // Eb = 2V - F + 2; a lost or extra triangle would break it.
    EXPECT_EQ(edges, 2 * static_cast<int>(m.n_vertices()) - static_cast<int>(m.n_faces()) + 2);
    // vdt eval sees it as 2D, none inverted.
    const nlohmann::json q = evalJson(file);
    EXPECT_EQ(q["simplices"], m.n_faces());
    EXPECT_EQ(q["inverted"], 0);
  }
}

TEST_F(FieldFiles, AMalformedMshIsExit2NamingFileAndLine) {
  write("bad.msh",
        "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n1 1 1 1\n3 1 0 1\n1\n0 0 zero\n$EndNodes\n");
  const RunResult r = runVdt("eval " + path("bad.msh"));
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find(path("bad.msh") + ":8: 'zero' is not a number"), std::string::npos) << r.out;
}

} // namespace
