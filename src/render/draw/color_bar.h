#pragma once
// The colour bar both mesh renderers (2D and 3D) draw at the right edge: the
// colour-map texture the mesh and the bar read, the value range it shows,
// and its overlay geometry (out-of-range markers, frame, gradient, ticks and
// labels) at a LegendLayout. The renderers differ in where the quantity's
// name goes and which values get labels; the rest is here.
#include "render/draw/screen_overlay.h"
#include "render/gl/gl_objects.h"
#include "render/view/picture_layout.h"
#include "render/view/ticks.h"

#include <glm/vec4.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace vdt::render {

inline constexpr int kColorMapSize = 256;
// The texture unit the colour map is bound to, for the mesh and the bar alike.
inline constexpr int kColorMapUnit = 0;

// Viridis as a 1D texture of kColorMapSize texels, linear, clamped.
class ColorMapTexture {
public:
  ColorMapTexture();
  GLuint id() const { return texture_.id(); }

private:
  GlTexture texture_;
};

// Minimum and maximum of the finite values; none when there are none.
template <class T> std::optional<std::pair<T, T>> finiteRange(std::span<const T> values) {
  T lo = std::numeric_limits<T>::infinity(), hi = -lo;
  for (T x : values)
    if (std::isfinite(x)) {
      lo = std::min(lo, x);
      hi = std::max(hi, x);
    }
  if (lo <= hi)
    return std::pair{lo, hi};
  return std::nullopt;
}

// The range the colours span: [lo, hi], except that one value or a reversed
// range is centred on its middle, so the bar still has an extent.
template <class T> std::pair<T, T> drawableRange(T lo, T hi) {
  if (!(hi > lo)) {
    const T mid = T(0.5) * (lo + hi);
    const T half = std::max(std::abs(mid) * T(0.05), T(1e-3));
    lo = mid - half;
    hi = mid + half;
  }
  return {lo, hi};
}

// The range the colours use: the data's minimum and maximum when automatic
// and there are data, else the fixed [lo, hi]; drawable either way.
template <class T>
std::pair<T, T> colorRange(bool automatic, T lo, T hi, const std::optional<std::pair<T, T>>& data) {
  if (automatic && data)
    return drawableRange(data->first, data->second);
  return drawableRange(lo, hi);
}

// Whether some of the data lie outside the shown range (beyond rounding):
// a marker past that end of the bar says so.
struct RangeOverflow {
  bool below = false;
  bool above = false;
};
template <class T> RangeOverflow rangeOverflow(const std::optional<std::pair<T, T>>& data, T lo, T hi) {
  const T tolerance = T(1e-6) * std::max(T(1), std::abs(hi - lo));
  return {data && data->first < lo - tolerance, data && data->second > hi + tolerance};
}

// The bar's labels, value and text, in drawing order.
using BarLabels = std::vector<std::pair<double, std::string>>;

// Adds a label for each of the nice ticks; with makeWay, a tick too close to
// a label already there (the range's ends, say) is left out.
void addTickLabels(BarLabels& labels, const Ticks& ticks, const LegendLayout& layout, const UiMetrics& m,
                   double lo, double hi, bool makeWay);

// The bar at layout for the range [lo, hi]: the out-of-range markers, the
// frame with the gradient inside it, then a tick and a text per label.
void appendColorBar(OverlayGeometry& ui, const LegendLayout& layout, const UiMetrics& m, double lo, double hi,
                    RangeOverflow overflow, const BarLabels& labels, const glm::vec4& ink);

} // namespace vdt::render
