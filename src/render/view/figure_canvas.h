#pragma once
// What a figure (a line plot, a histogram: figure_plots.h) is drawn on, in
// figure pixels (y downwards): the SVG writer (svg_figure.h) and the raster
// one (figure_raster.h) implement it, so the two formats share one layout.
#include <glm/vec2.hpp>

#include <string>
#include <vector>

namespace vdt::render {

enum class TextAnchor { Start, Middle, End };

class FigureCanvas {
public:
  virtual ~FigureCanvas() = default;
  // Colours are "#rrggbb".
  virtual void line(glm::dvec2 a, glm::dvec2 b, const char* colour, double width) = 0;
  virtual void polyline(const std::vector<glm::dvec2>& points, const char* colour, double width) = 0;
  virtual void outline(double x, double y, double w, double h, const char* colour) = 0;
  // `at`: the baseline point the anchor refers to; vertical text reads
  // upwards (turned 90 degrees anticlockwise about `at`).
  virtual void text(glm::dvec2 at, const std::string& s, TextAnchor anchor, int size,
                    bool vertical = false) = 0;
};

} // namespace vdt::render
