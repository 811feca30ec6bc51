#pragma once
// Vector figures for papers and slides: a 2D mesh coloured by a per-triangle
// quantity with its colour bar, line plots against iteration and
// histograms, as SVG text (the same colour map and tick rules as the
// pictures). Pure text, no GL.
#include "render/view/figure_plots.h"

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

// The plots of figure_plots.h as SVG: 720x440, axes, ticks, labels, legend.
std::string svgLinePlot(const SvgPlot& plot);
std::string svgHistogram(const SvgHistogram& h);

} // namespace vdt::render
