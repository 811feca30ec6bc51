#pragma once
// Vector figures for papers and slides: a 2D mesh coloured by a per-triangle
// quantity with its colour bar, line plots against iteration and
// histograms, as SVG text (the same colour map and tick rules as the
// pictures). Pure text, no GL.
#include <array>
#include <cstdint>
#include <glm/vec2.hpp>
#include <string>
#include <vector>

namespace vdt::render {

struct SvgMesh {
  std::vector<glm::dvec2> positions;
  std::vector<std::array<std::uint32_t, 3>> triangles;
  std::vector<float> values; // per triangle, coloured over [lo, hi]
  float lo = 0.0f, hi = 1.0f;
  std::string title, barLabel;
};
// The mesh in an 800x600 figure: triangles filled by viridis, edges, the
// colour bar with ticks on the right, the title above.
std::string svgMesh(const SvgMesh& mesh);

struct SvgSeries {
  std::string name;
  std::vector<double> x, y;
};
struct SvgPlot {
  std::string title, xLabel, yLabel;
  std::vector<SvgSeries> series; // one colour each, with a legend
  bool logY = false;             // non-positive values are left out
};
// Lines in a 720x440 figure with axes, ticks, labels and a legend.
std::string svgLinePlot(const SvgPlot& plot);

struct SvgHistogram {
  std::string title, xLabel;
  double lo = 0.0, bin = 1.0;    // bin k covers [lo + k bin, lo + (k + 1) bin)
  std::vector<SvgSeries> series; // y: the counts (x unused), drawn as steps
};
std::string svgHistogram(const SvgHistogram& h);

} // namespace vdt::render
