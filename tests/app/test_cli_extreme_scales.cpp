// Issue 13, item 4: extreme but finite coordinates. The same random points
// at scales 1 (the reference), 2^1003 (up to 1.7e308), 1e300, 1e-300 and
// 2^-1074 (every coordinate subnormal), in 2D and 3D: eval gives the same
// finite energy and angles, optimize really iterates, the files written
// keep the input's coordinates bit for bit, and render draws a mesh. A set
// no single power of two can bring into range is refused, naming the file.
#include "cli_test_util.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#define STB_IMAGE_IMPLEMENTATION
#define STB_IMAGE_STATIC // test_cli2.cpp has its own copy
#include <stb/stb_image.h>

#include <array>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

using vdt_test::RunResult;
using vdt_test::runVdt;

namespace {

const char* kScales[] = {"max", "1e300", "1e-300", "denormal"};

std::string corpus(int dim, const std::string& scale) {
  return vdt_test::corpusFile("xyz/scaled" + std::to_string(dim) + "_" + scale + ".xyz");
}

// Every number of a point file, in order (comment lines skipped).
std::vector<double> numbersOf(const std::string& file) {
  std::ifstream in(file);
  std::vector<double> out;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#')
      continue;
    std::istringstream s(line);
    for (std::string w; s >> w;)
      out.push_back(std::strtod(w.c_str(), nullptr));
  }
  return out;
}

// The coordinates of a Medit file's vertices, as points of `dim` numbers.
std::set<std::vector<double>> meditVertices(const std::string& file) {
  std::ifstream in(file);
  std::string word;
  while (in >> word && word != "Vertices") {
  }
  std::size_t n = 0;
  in >> n;
  std::set<std::vector<double>> out;
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<double> p(3);
    std::string w;
    for (double& c : p) {
      in >> w;
      c = std::strtod(w.c_str(), nullptr);
    }
    in >> w; // reference
    out.insert(p);
  }
  return out;
}

class CliExtremeScales : public vdt_test::ScratchDirTest {
protected:
  CliExtremeScales() : ScratchDirTest("vdt_extreme_scales_") {}
  nlohmann::json eval(const std::string& file) const {
    const RunResult r = runVdt("eval " + file);
    EXPECT_EQ(r.code, 0) << file << ": " << r.out;
    // After the note on stderr that a point file is triangulated.
    const auto json = r.out.find('{');
    return r.code == 0 && json != std::string::npos ? nlohmann::json::parse(r.out.substr(json))
                                                    : nlohmann::json{};
  }
  nlohmann::json optimize(const std::string& file, const std::string& out) const {
    const RunResult r =
        runVdt("optimize --in " + file + " --iters 8 --check --quiet --no-pictures --out " + out);
    EXPECT_EQ(r.code, 0) << file << ": " << r.out;
    return nlohmann::json::parse(read(out + "/stats.json"));
  }
};

void expectSameQuality(const nlohmann::json& q, const nlohmann::json& ref, const std::string& what,
                       const char* angleMin, const char* angleMax) {
  ASSERT_TRUE(q.contains("energy") && q["energy"].is_number()) << what << ": " << q.dump();
  const double e = q["energy"], e0 = ref["energy"];
  EXPECT_TRUE(std::isfinite(e)) << what;
  EXPECT_NEAR(e, e0, 1e-12 * e0) << what;
  EXPECT_NEAR(q[angleMin].get<double>(), ref[angleMin].get<double>(), 1e-9) << what;
  EXPECT_NEAR(q[angleMax].get<double>(), ref[angleMax].get<double>(), 1e-9) << what;
  EXPECT_EQ(q["simplices"], ref["simplices"]) << what;
}

TEST_F(CliExtremeScales, EvalGivesTheEnergyAndAnglesOfTheUnscaledPoints) {
  for (int dim : {2, 3}) {
    const nlohmann::json ref = eval(corpus(dim, "unit"));
    for (const char* scale : kScales)
      expectSameQuality(eval(corpus(dim, scale)), ref, corpus(dim, scale),
                        dim == 2 ? "angle_min_deg" : "dihedral_min_deg",
                        dim == 2 ? "angle_max_deg" : "dihedral_max_deg");
  }
}

TEST_F(CliExtremeScales, OptimizeIteratesAsOnTheUnscaledPoints) {
  for (int dim : {2, 3}) {
    const nlohmann::json ref = optimize(corpus(dim, "unit"), path("unit"));
    ASSERT_EQ(ref["iterations"], 8);
    ASSERT_GT(ref["after"]["energy"].get<double>(), ref["before"]["energy"].get<double>());
    for (const char* scale : kScales) {
      const std::string what = corpus(dim, scale);
      const nlohmann::json s = optimize(what, path(scale));
      EXPECT_EQ(s["iterations"], 8) << what;
      EXPECT_EQ(s["converged"], false) << what;
      expectSameQuality(s["before"], ref["before"], what, dim == 2 ? "angle_min_deg" : "dihedral_min_deg",
                        dim == 2 ? "angle_max_deg" : "dihedral_max_deg");
      const double e = s["after"]["energy"], e0 = ref["after"]["energy"];
      // The powers of two scale every floating operation exactly; the
      // decimal scales start from rounded points.
      EXPECT_NEAR(e, e0, 1e-9 * e0) << what;
      // Displacements in the input's units, finite.
      std::istringstream history(read(path(scale) + "/history.csv"));
      std::string row;
      std::getline(history, row);
      std::getline(history, row);
      std::getline(history, row); // iteration 1
      const double moved = std::strtod(row.substr(row.find(',', row.find(',') + 1) + 1).c_str(), nullptr);
      EXPECT_TRUE(std::isfinite(moved) && moved > 0.0) << what << ": " << row;
    }
  }
}

TEST_F(CliExtremeScales, MeshFilesKeepTheInputCoordinatesBitForBit) {
  for (const char* scale : kScales) {
    const std::string in = corpus(3, scale);
    const RunResult r = runVdt("triangulate --in " + in + " --out " + path("t.mesh"));
    ASSERT_EQ(r.code, 0) << r.out;
    const std::vector<double> numbers = numbersOf(in);
    std::set<std::vector<double>> points;
    for (std::size_t i = 0; i + 2 < numbers.size(); i += 3)
      points.insert({numbers[i], numbers[i + 1], numbers[i + 2]});
    EXPECT_EQ(meditVertices(path("t.mesh")), points) << in;
    // And the mesh file evaluates as its points do.
    expectSameQuality(eval(path("t.mesh")), eval(in), in, "dihedral_min_deg", "dihedral_max_deg");
    // After optimisation the hull's vertices are where they were.
    optimize(in, path("o"));
    std::size_t kept = 0;
    for (const auto& p : meditVertices(path("o/after.mesh")))
      kept += points.count(p);
    const nlohmann::json stats = nlohmann::json::parse(read(path("o/stats.json")));
    EXPECT_GE(kept, stats["boundary_vertices"].get<std::size_t>()) << in;
  }
}

TEST_F(CliExtremeScales, RenderDrawsTheMesh) {
  for (int dim : {2, 3})
    for (const char* scale : kScales) {
      const std::string in = corpus(dim, scale);
      const RunResult r = runVdt("render --in " + in + " --size 400x300 --out " + path("r.png"));
      if (r.code != 0 && r.out.find("OSMesa") != std::string::npos)
        GTEST_SKIP() << "no offscreen GL: " << r.out;
      ASSERT_EQ(r.code, 0) << in << ": " << r.out;
      int w = 0, h = 0, n = 0;
      unsigned char* px = stbi_load(path("r.png").c_str(), &w, &h, &n, 3);
      ASSERT_NE(px, nullptr) << in;
      ASSERT_EQ(w, 400);
      // The mesh's area, left of the colour bar and below the title.
      std::set<std::array<int, 3>> colours;
      for (int y = 70; y < 230; ++y)
        for (int x = 30; x < 200; ++x) {
          const unsigned char* c = px + 3 * (y * w + x);
          colours.insert({c[0], c[1], c[2]});
        }
      stbi_image_free(px);
      EXPECT_GT(colours.size(), 20u) << in << ": a mesh, not a blank picture";
    }
}

TEST_F(CliExtremeScales, ASpanNoPowerOfTwoFitsIsRefusedNamingTheFile) {
  const std::string in = vdt_test::corpusFile("xyz/scale_span_too_wide2.xyz");
  for (const std::string& command : {"eval " + in, "optimize --in " + in + " --out " + path("o")}) {
    const RunResult r = runVdt(command);
    EXPECT_EQ(r.code, 2) << r.out;
    EXPECT_NE(r.out.find(in + ": the coordinates span too many orders of magnitude"), std::string::npos)
        << r.out;
  }
}

} // namespace
