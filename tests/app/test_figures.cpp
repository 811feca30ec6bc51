// vdt figures: every figure of each energy's run is written as well-formed
// SVG with its numbers in CSV, the runs start from the same iteration 0,
// the histograms count every angle, and a bad energy leaves nothing behind.
#include "cli_test_util.h"

#include <cmath>
#include <fstream>
#include <gtest/gtest.h>
#include <map>
#include <sstream>

namespace {

class Figures : public vdt_test::ScratchDirTest {
protected:
  Figures() : ScratchDirTest("vdt_figures_") {}
};

std::vector<std::vector<std::string>> csv(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::istringstream l(line);
    std::string cell;
    while (std::getline(l, cell, ','))
      cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}

TEST_F(Figures, EachEnergysRunIsWrittenAsSvgAndCsv) {
  const auto r =
      vdt_test::runVdt("figures --random 200 --seed 4 --iters 15 --no-pictures --out " + path("f"));
  ASSERT_EQ(r.code, 0) << r.out;
  for (const char* name :
       {"energy.svg", "min_angle.svg", "angles.svg", "mesh_initial.svg", "mesh_hyperbolic.svg",
        "mesh_odt.svg", "mesh_cvt.svg", "energy.csv", "min_angle.csv", "angles.csv"})
    EXPECT_TRUE(std::filesystem::exists(path("f/" + std::string(name)))) << name;
  // Well-formed XML, as a browser or Inkscape reads it.
  const auto xml = vdt_test::runCommand("/usr/bin/python3 -c \"import sys, xml.etree.ElementTree as E; "
                                        "[E.parse(f) for f in sys.argv[1:]]\" " +
                                        path("f/energy.svg") + " " + path("f/angles.svg") + " " +
                                        path("f/mesh_odt.svg") + " " + path("f/min_angle.svg"));
  EXPECT_EQ(xml.code, 0) << xml.out;

  // The three runs start from the same mesh, and the hyperbolic run raises its energy.
  std::map<std::string, std::vector<double>> energy;
  const auto rows = csv(read(path("f/energy.csv")));
  ASSERT_GT(rows.size(), 3u);
  for (std::size_t i = 1; i < rows.size(); ++i)
    energy[rows[i][0]].push_back(std::stod(rows[i][2]));
  ASSERT_EQ(energy.size(), 3u);
  EXPECT_EQ(energy["hyperbolic"].front(), energy["odt"].front());
  EXPECT_EQ(energy["hyperbolic"].front(), energy["cvt"].front());
  EXPECT_GT(energy["hyperbolic"].back(), energy["hyperbolic"].front());
  for (const auto& [name, e] : energy)
    EXPECT_LE(e.size(), 16u) << name; // iteration 0 and at most --iters

  // Every column of the histogram counts all 3 angles of every triangle:
  // the same total before and after (flips keep the triangle count).
  const auto bins = csv(read(path("f/angles.csv")));
  ASSERT_EQ(bins.front().size(), 6u); // bin bounds, initial, three energies
  std::vector<double> totals(4, 0.0);
  for (std::size_t i = 1; i < bins.size(); ++i)
    for (std::size_t c = 0; c < 4; ++c)
      totals[c] += std::stod(bins[i][c + 2]);
  EXPECT_GT(totals[0], 0.0);
  EXPECT_EQ(std::fmod(totals[0], 3.0), 0.0);
  for (std::size_t c = 1; c < 4; ++c)
    EXPECT_EQ(totals[c], totals[0]) << bins.front()[c + 2];
}

TEST_F(Figures, OneEnergyAndIn3D) {
  const auto r = vdt_test::runVdt(
      "figures --random 300 --dim 3 --energy hyperbolic --iters 5 --no-pictures --out " + path("g"));
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_TRUE(std::filesystem::exists(path("g/energy.svg")));
  EXPECT_TRUE(std::filesystem::exists(path("g/angles.csv")));
  EXPECT_FALSE(std::filesystem::exists(path("g/mesh_odt.svg")));
  EXPECT_NE(read(path("g/angles.svg")).find("dihedral angle"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(path("g/energy.png"))); // --no-pictures: no PNG at all
}

// With pictures, each plot is also a PNG for slides (figure_raster.h: the
// SVG's layout at twice its size).
TEST_F(Figures, ThePlotsAreAlsoPictures) {
  const auto r = vdt_test::runVdt("figures --random 150 --energy hyperbolic --iters 3 --out " + path("h"));
  ASSERT_EQ(r.code, 0) << r.out;
  for (const char* name : {"energy.png", "min_angle.png", "angles.png"})
    EXPECT_EQ(vdt_test::pngSize(read(path("h/" + std::string(name)))), std::make_pair(1440u, 880u)) << name;
}

TEST_F(Figures, ABadEnergyIsAUsageErrorAndWritesNothing) {
  const auto r = vdt_test::runVdt("figures --random 100 --energy lloyd --out " + path("h"));
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_FALSE(std::filesystem::exists(path("h")));
}

} // namespace
