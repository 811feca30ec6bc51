#pragma once
// Where things go in a 2D picture: the title line at the top left, the colour
// bar with its ticks and label at the right edge, the mesh in what is left.
// Sizes are pixels scaled by Style2::uiScale, independent of the view's zoom.
// Pure math, no GL; shared by the renderer, the app (fitting the view) and
// the tests (finding the colour bar).
#include "render/view/style2.h"
#include "render/view/ticks.h"
#include "render/view/view2.h"

#include <string>
#include <string_view>

namespace vdt::render {

struct UiMetrics {
  float margin;     // picture edge to UI, and around the mesh
  float gap;        // between neighbouring UI items
  float textScale;  // font units to pixels, a whole number
  float textHeight; // capital height in pixels
  float lineWidth;  // outlines and ticks, whole pixels
};
UiMetrics uiMetrics2(const Style2& style);

struct LegendLayout {
  PixelRect column;   // the area the legend takes at the right edge
  PixelRect bar;      // the gradient (t = 0 at its bottom, 1 at its top)
  float tickX;        // ticks run from bar's right edge to tickX
  float labelX;       // left edge of the tick labels
  glm::vec2 labelPos; // top left of the quantity's name, above the bar
  float markerHeight; // out-of-range triangles below/above the bar
};
// The legend for this style in a width x height picture (also when the
// legend is off, so the picture does not jump when it is toggled: then the
// column is empty).
LegendLayout legendLayout2(const Style2& style, int width, int height);

// The pieces legendLayout2 and the 3D legend (mesh_renderer3.h, with the name
// upright beside the labels) are both built from.
struct LegendSizes {
  float barWidth;
  float tickLength;
  float markerHeight;
  float labelWidth; // room for tick labels as wide as labelSample
  float nameWidth;  // the quantity's name
};
LegendSizes legendSizes(const UiMetrics& m, float uiScale, std::string_view labelSample,
                        std::string_view name);
// The layout of a legend that is off: an empty column at the right edge.
LegendLayout hiddenLegend(int width, int height);
// Puts the bar at (barX, barY) and the ticks and labels right of it.
void placeLegendBar(LegendLayout& layout, const LegendSizes& sizes, const UiMetrics& m, float barX,
                    float barY, float barHeight);
// The picture minus the title line (when shown) and the legend column.
PixelRect meshAreaBeside(const UiMetrics& m, const LegendLayout& legend, bool showTitle, bool showLegend,
                         int width, int height);

// Where the mesh is framed: the picture minus the title line and the legend.
PixelRect meshArea2(const Style2& style, int width, int height);

// The view that frames `bounds` in meshArea with the UI margin around it.
View2 fitView2(const Box2& bounds, const Style2& style, int width, int height);

// Pixel y of value v on the bar for the range [lo, hi] (clamped to the bar).
float barY(const LegendLayout& layout, double v, double lo, double hi);

// "iteration 12   E = 1833.3327   1000 vertices, 1946 triangles".
std::string defaultTitle2(int iteration, double energy, std::size_t vertices, std::size_t triangles);

} // namespace vdt::render
