#include "ui/panels/panel_inspector2.h"

#include "optim/energy/ideal_tetrahedron.h"
#include "optim/energy/lobachevsky.h"
#include "ui/panels/panel_inspector.h"
#include "ui/panels/snapshot_metrics2.h"
#include "ui/widgets/half_space_picture.h"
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

// The ideal tetrahedron over the triangle, in the panel or (for a lecture)
// in a window of its own. The camera and the choice are the UI thread's.
void drawHalfSpace(const TriangleInspection& t) {
  static HalfSpaceCamera camera;
  static bool ownWindow = false;
  if (!ImGui::CollapsingHeader("ideal tetrahedron (upper half-space)", ImGuiTreeNodeFlags_DefaultOpen))
    return;
  const IdealTetrahedron tet = idealTetrahedron(t.positions[0], t.positions[1], t.positions[2]);
  const unsigned names[3] = {t.vertices[0], t.vertices[1], t.vertices[2]};
  ImGui::Checkbox("in a window of its own", &ownWindow);
  itemTooltip("A larger picture in a window that can be moved and resized, for a lecture.");
  ImGui::TextWrapped("volume = %.4f + %.4f + %.4f = %.4f (at most 3 Lambda(pi/3) = %.4f, equilateral)",
                     tet.lambda[0], tet.lambda[1], tet.lambda[2], tet.volume,
                     3.0 * lobachevsky(std::numbers::pi / 3.0));
  if (!ownWindow) {
    drawHalfSpacePicture("##halfspace", tet, names, camera, ImVec2(-1.0f, 220.0f));
    return;
  }
  const ImVec2 screen = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowSize(ImVec2(520.0f, 520.0f), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowPos(ImVec2(0.5f * screen.x, 0.5f * screen.y), ImGuiCond_FirstUseEver,
                          ImVec2(0.5f, 0.5f));
  if (ImGui::Begin("Ideal tetrahedron", &ownWindow)) {
    ImGui::TextWrapped("triangle %u, %u, %u: volume %.4f = its energy", names[0], names[1], names[2],
                       tet.volume);
    drawHalfSpacePicture("##halfspace_window", tet, names, camera, ImVec2(-1.0f, -1.0f));
  }
  ImGui::End();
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
  drawHalfSpace(t);
}

} // namespace

bool drawInspectorPanel2(const Snapshot2* s, ViewSettings2& view, ItemRect* fieldRect) {
  return drawInspector(
      kLabels, s ? int(s->triangles.size()) : 0, view.selectedTriangle, view.showGradients, fieldRect,
      [&](int triangle) { return s ? inspectTriangle(*s, triangle) : TriangleInspection{}; }, drawTriangle);
}

} // namespace vdt::ui
