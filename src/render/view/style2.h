#pragma once
// What a 2D picture shows and how: the quantity that colours the triangles,
// its value range, overlays and their sizes. Plain data, set by the panels.
#include <glm/vec4.hpp>

#include <array>
#include <string>

namespace vdt::render {

// The per-triangle quantities of MeshState2 (SPEC §1.4).
enum class Quantity2 { EnergyRatio, MinAngle, RadiusRatio };
inline constexpr int kQuantity2Count = 3;

// "energy ratio", "min angle (deg)", "radius ratio 2r/R": the colour bar's label.
const char* quantityLabel(Quantity2 q);

struct ValueRange {
  bool automatic = false; // from the data's minimum and maximum
  float lo = 0.0f;        // fixed range, used when !automatic
  float hi = 1.0f;
};

// Fixed ranges that keep colours comparable between iterations and meshes:
// energy ratio [0.8, 1] (most triangles of a reasonable mesh lie there),
// minimum angle [0°, 60°], radius ratio [0, 1].
ValueRange defaultRange(Quantity2 q);

struct Style2 {
  Quantity2 quantity = Quantity2::EnergyRatio;
  std::array<ValueRange, kQuantity2Count> ranges{defaultRange(Quantity2::EnergyRatio),
                                                 defaultRange(Quantity2::MinAngle),
                                                 defaultRange(Quantity2::RadiusRatio)};

  bool showEdges = true;
  bool showFixed = true;      // dots on fixed (boundary) vertices
  bool showFlipped = true;    // edges flipped in the last iteration
  bool showLegend = true;     // colour bar at the right edge
  bool showTitle = true;      // "iteration 12   E = 1833.3327" at the top left
  int highlightTriangle = -1; // outlined (the inspector's pick); -1: none

  // Every size below is in pixels at uiScale 1; a 2x screenshot uses uiScale 2
  // so lines, dots and text keep their size relative to the picture.
  float uiScale = 1.0f;
  float edgeWidth = 1.0f;
  float flippedWidth = 2.5f;
  float highlightWidth = 3.0f;
  float fixedRadius = 3.5f;
  // Edges shorter than this on screen fade out, so a dense mesh seen from far
  // away shows its colours rather than a black mass of lines.
  float edgeFadeLength = 6.0f;
  float textScale = 2.0f; // stb_easy_font units to pixels (rounded to whole pixels)

  // sRGB colours, alpha 1 unless said otherwise.
  glm::vec4 background{1.0f, 1.0f, 1.0f, 1.0f};
  glm::vec4 edgeColor{0.08f, 0.08f, 0.10f, 1.0f};
  glm::vec4 fixedColor{0.05f, 0.05f, 0.05f, 1.0f};
  glm::vec4 fixedRim{1.0f, 1.0f, 1.0f, 1.0f};
  glm::vec4 flippedColor{1.0f, 0.27f, 0.0f, 1.0f}; // orange-red, absent from viridis
  glm::vec4 highlightColor{1.0f, 0.0f, 0.85f, 1.0f};
  glm::vec4 nanColor{0.6f, 0.6f, 0.6f, 1.0f}; // a triangle whose value is not a number
  glm::vec4 textColor{0.1f, 0.1f, 0.1f, 1.0f};

  // Shown instead of the automatic title when not empty.
  std::string title;
  // Clear to the background first (off when drawing over something else).
  bool clear = true;

  ValueRange& range() { return ranges[static_cast<std::size_t>(quantity)]; }
  const ValueRange& range() const { return ranges[static_cast<std::size_t>(quantity)]; }
};

} // namespace vdt::render
