#include "ui/panels/panel_inspector2.h"

#include "optim/energy/lobachevsky.h"
#include "ui/panels/panel_inspector.h"
#include "ui/panels/snapshot_metrics2.h"
#include "ui/widgets/plot_widget.h"

#include <numbers>
#include <utility>
#include <vector>
namespace vdt::ui {

namespace {

constexpr InspectorLabels kLabels{"triangle", "0000000",
                                  "Click a triangle in the view, or type its index (-1: none).",
                                  "no triangle selected"};

// The Lobachevsky curve with the triangle's three angles on it: the energy
// is the sum of the three heights, largest for the equilateral triangle
// (all three at 60 deg).
void drawLobachevskyPlot(const TriangleInspection& t) {
  static const std::pair<std::vector<double>, std::vector<double>> curve = [] {
    std::vector<double> x, y;
    for (int d = 0; d <= 180; ++d) {
      x.push_back(d);
      y.push_back(lobachevsky(d * std::numbers::pi / 180.0));
    }
    return std::make_pair(x, y);
  }();
  LinePlot plot;
  plot.xLabel = "angle (deg)";
  plot.yLabel = "Lambda";
  plot.series.push_back({"Lambda", curve.first, curve.second, 0});
  for (std::size_t i = 0; i < 3; ++i)
    plot.points.push_back({t.anglesDeg[i], t.lambda[i]});
  drawLinePlot("##lobachevsky", plot, ImVec2(-1.0f, 120.0f));
  itemTooltip("The Lobachevsky function Lambda(angle) = -integral of log|2 sin t| from 0 to the angle, with "
              "this triangle's three angles on it: its energy is the sum of their heights.");
}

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
  drawLobachevskyPlot(t);
}

} // namespace

bool drawInspectorPanel2(const Snapshot2* s, ViewSettings2& view, ItemRect* fieldRect) {
  return drawInspector(
      kLabels, s ? int(s->triangles.size()) : 0, view.selectedTriangle, view.showGradients, fieldRect,
      [&](int triangle) { return s ? inspectTriangle(*s, triangle) : TriangleInspection{}; }, drawTriangle);
}

} // namespace vdt::ui
