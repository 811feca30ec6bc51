// The command-line contract of SPEC §3 in 3D, through the real `vdt`
// executable: the dimension follows the input, both constructions agree,
// files round-trip, stats.json and eval carry the 3D keys, bad input is
// exit 2 with the file and line.
#include "cli_test_util.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>

namespace fs = std::filesystem;
using vdt_test::RunResult;
using vdt_test::runVdt;

namespace {

class Cli3 : public vdt_test::ScratchDirTest {
protected:
  Cli3() : ScratchDirTest("vdt_cli3_") {}
  nlohmann::json evalJson(const std::string& file) const {
    const RunResult r = runVdt("eval " + file + " 2>/dev/null");
    EXPECT_EQ(r.code, 0) << r.out;
    return nlohmann::json::parse(r.out);
  }
};

const char* kQ3Keys[] = {"simplices",
                         "energy",
                         "energy_ratio",
                         "delaunay",
                         "inverted",
                         "dihedral_min_deg",
                         "dihedral_max_deg",
                         "frac_min_dihedral_lt_10",
                         "frac_min_dihedral_lt_20",
                         "frac_max_dihedral_gt_160",
                         "min_sine_min",
                         "volume_length_min",
                         "radius_ratio_min",
                         "dihedral_histogram"};

TEST_F(Cli3, BothConstructionsWriteTheSameMeshInEveryFormat) {
  const RunResult a = runVdt("triangulate --random 3000 --dim 3 --seed 4 --out " + path("inc.mesh"));
  ASSERT_EQ(a.code, 0) << a.out;
  const RunResult b =
      runVdt("triangulate --random 3000 --dim 3 --seed 4 --delaunay quickhull --out " + path("qh.ele"));
  ASSERT_EQ(b.code, 0) << b.out;
  EXPECT_TRUE(fs::exists(path("qh.node")));
  ASSERT_EQ(runVdt("triangulate --random 3000 --dim 3 --seed 4 --out " + path("m.vtk")).code, 0);
  EXPECT_NE(read(path("m.vtk")).find("UNSTRUCTURED_GRID"), std::string::npos);
  const nlohmann::json qa = evalJson(path("inc.mesh")), qb = evalJson(path("qh.ele"));
  for (const char* k : kQ3Keys)
    EXPECT_TRUE(qa.contains(k)) << k;
  EXPECT_EQ(qa["simplices"], qb["simplices"]);
  EXPECT_EQ(qa["energy"], qb["energy"]) << "same tets, summed in a fixed order";
  EXPECT_TRUE(qa["delaunay"].get<bool>());
  EXPECT_EQ(qa["inverted"], 0);
  EXPECT_EQ(qa["dihedral_histogram"].size(), 180u);
}

TEST_F(Cli3, ThreeDPointFileIsTriangulatedIn3D) {
  write("p.xyz", "# a cube's corners and its centre\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n0 0 1\n1 0 1\n0 1 1\n1 1 1\n"
                 "0.5,0.5,0.5\n");
  const RunResult r = runVdt("triangulate --in " + path("p.xyz") + " --out " + path("c.mesh"));
  ASSERT_EQ(r.code, 0) << r.out;
  const nlohmann::json q = evalJson(path("c.mesh"));
  EXPECT_EQ(q["simplices"], 12) << "the centre joined to the 12 triangles of the cube's faces";
  EXPECT_TRUE(q["delaunay"].get<bool>());
}

TEST_F(Cli3, OptimizeWritesStatsHistoryMeshesAndPictures) {
  const RunResult r =
      runVdt("optimize --random 400 --dim 3 --iters 30 --quiet --out " + path("res") + " --format ele");
  ASSERT_EQ(r.code, 0) << r.out;
  for (const char* f : {"stats.json", "history.csv", "before.ele", "before.node", "after.ele", "after.node",
                        "before.png", "after.png"})
    EXPECT_TRUE(fs::exists(path("res/" + std::string(f)))) << f;
  const nlohmann::json s = nlohmann::json::parse(read(path("res/stats.json")));
  for (const char* k :
       {"dim", "vertices", "boundary_vertices", "iterations", "seconds", "converged", "before", "after"})
    EXPECT_TRUE(s.contains(k)) << k;
  EXPECT_EQ(s["dim"], 3);
  EXPECT_EQ(s["vertices"], 400);
  for (const char* k : kQ3Keys)
    EXPECT_TRUE(s["after"].contains(k)) << k;
  EXPECT_GT(s["after"]["energy"].get<double>(), s["before"]["energy"].get<double>());
  EXPECT_TRUE(s["after"]["delaunay"].get<bool>());
  EXPECT_EQ(s["after"]["inverted"], 0);
  EXPECT_LT(s["after"]["frac_min_dihedral_lt_10"].get<double>(),
            s["before"]["frac_min_dihedral_lt_10"].get<double>());
  // after.ele holds what stats.json describes.
  const nlohmann::json q = evalJson(path("res/after.ele"));
  EXPECT_EQ(q["simplices"], s["after"]["simplices"]);
  EXPECT_NEAR(q["energy"].get<double>(), s["after"]["energy"].get<double>(),
              1e-9 * q["energy"].get<double>());
  // One history row per iteration plus the header and iteration 0.
  const std::string h = read(path("res/history.csv"));
  EXPECT_EQ(std::count(h.begin(), h.end(), '\n'), s["iterations"].get<long>() + 2);
}

TEST_F(Cli3, ThesisSchemeRunsAndReportsItsRepairs) {
  const RunResult r = runVdt("optimize --random 200 --dim 3 --scheme thesis --iters 3 --check --quiet "
                             "--no-pictures --out " +
                             path("res"));
  ASSERT_EQ(r.code, 0) << r.out;
  const nlohmann::json s = nlohmann::json::parse(read(path("res/stats.json")));
  EXPECT_TRUE(s["repair"].contains("rebuilds"));
  EXPECT_TRUE(s["after"]["delaunay"].get<bool>());
}

TEST_F(Cli3, RenderDrawsA3DMeshFile) {
  ASSERT_EQ(runVdt("triangulate --random 300 --domain cube-shell --out " + path("m.mesh")).code, 0);
  const RunResult r = runVdt("render " + path("m.mesh") + " --size 400x300 --out " + path("m.png"));
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_GT(fs::file_size(path("m.png")), 1000u);
}

TEST_F(Cli3, BadInputIsExitTwoWithFileAndLine) {
  write("bad.mesh", "MeshVersionFormatted 2\nDimension 3\nVertices\n2\n0 0 0 0\n1 x 0 0\nEnd\n");
  RunResult r = runVdt("eval " + path("bad.mesh"));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("bad.mesh:6"), std::string::npos) << r.out;
  write("flat.xyz", "0 0 0\n1 0 0\n0 1 0\n1 1 0\n");
  r = runVdt("triangulate --in " + path("flat.xyz") + " --dim 3 --out " + path("f.mesh"));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("coplanar"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(path("f.mesh")));
  r = runVdt("triangulate --random 100 --domain disk --dim 3 --out " + path("d.mesh"));
  EXPECT_EQ(r.code, 2) << r.out;
  r = runVdt("optimize --random 100 --dim 3 --format off --out " + path("o"));
  EXPECT_EQ(r.code, 2) << r.out;
}

} // namespace
