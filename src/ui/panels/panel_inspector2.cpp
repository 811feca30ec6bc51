#include "ui/panels/panel_inspector2.h"

#include "ui/panels/panel_inspector.h"
#include "ui/panels/snapshot_metrics2.h"

namespace vdt::ui {

namespace {

constexpr InspectorLabels kLabels{"triangle", "0000000",
                                  "Click a triangle in the view, or type its index (-1: none).",
                                  "no triangle selected"};

void drawTriangle(const TriangleInspection& t) {
  drawInspectorTable("##angles", {"vertex", "angle (deg)", "Lambda(angle)"}, 3, [&](std::size_t i) {
    cellText(0, "%u%s", t.vertices[i], t.fixed[i] ? " fixed" : "");
    cellText(1, "%.4f", t.anglesDeg[i]);
    cellText(2, "%.8f", t.lambda[i]);
  });
  drawInspectorTable("##positions", {"vertex", "x, y", "dE/dv"}, 3, [&](std::size_t i) {
    cellText(0, "%u", t.vertices[i]);
    cellText(1, "%.5g, %.5g", t.positions[i].x, t.positions[i].y);
    cellText(2, "%.3g, %.3g", t.gradient[i].x, t.gradient[i].y);
  });
  drawElementEnergy(
      t.energy, t.energyRatio,
      "Lambda(a) + Lambda(b) + Lambda(c); the ratio is to 3 Lambda(pi/3), the equilateral triangle.");
}

} // namespace

bool drawInspectorPanel2(const Snapshot2* s, ViewSettings2& view, ItemRect* fieldRect) {
  return drawInspector(
      kLabels, s ? int(s->triangles.size()) : 0, view.selectedTriangle, view.showGradients, fieldRect,
      [&](int triangle) { return s ? inspectTriangle(*s, triangle) : TriangleInspection{}; }, drawTriangle);
}

} // namespace vdt::ui
