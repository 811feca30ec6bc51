#include "ui/panels/panel_inspector3.h"

#include "core/tet/quality3.h"
#include "core/tet/tet_numbering.h"
#include "optim/energy/tet_energy.h"
#include "ui/panels/panel_inspector.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace vdt::ui {

namespace {

double degrees(double radians) {
  return radians * (180.0 / std::numbers::pi);
}

constexpr InspectorLabels kLabels{"tet", "00000000", "Click a tet in the view, or type its index (-1: none).",
                                  "none selected - click a tet"};

void drawTet(const TetInspection& t) {
  drawInspectorTable("##tetvertices", {"vertex", "x, y, z"}, 4, [&](std::size_t i) {
    cellText(0, "%zu: %u%s", i, t.vertices[i], t.boundary[i] ? " hull" : "");
    cellText(1, "%.5g, %.5g, %.5g", t.positions[i].x, t.positions[i].y, t.positions[i].z);
  });
  drawInspectorTable("##tetgradients", {"vertex", "dE/dp", "length"}, 4, [&](std::size_t i) {
    const glm::dvec3& g = t.gradient[i];
    cellText(0, "%zu", i);
    cellText(1, "%.3g, %.3g, %.3g", g.x, g.y, g.z);
    cellText(2, "%.3g", glm::length(g));
  });
  // The 10 angles of the ideal 4-simplex: the energy is 4π²/3 − (π/3)·Σ;
  // "pull" is each one's share of the gradient, the strongest marked.
  auto pullText = [&](int column, std::size_t k) {
    cellText(column, "%+.0f%%%s", 100.0 * t.pull[k], int(k) == t.strongestPull ? " <" : "");
  };
  drawInspectorTable("##tetdihedrals", {"edge", "dihedral (deg)", "pull"}, 6, [&](std::size_t k) {
    cellText(0, "%d%d", kEdgeVertex[k][0], kEdgeVertex[k][1]);
    cellText(1, "%.4f", t.dihedralDeg[k]);
    pullText(2, k);
  });
  drawInspectorTable("##tetphis", {"face", "phi (deg)", "pull"}, 4, [&](std::size_t k) {
    cellText(0, "opp. %zu", k);
    cellText(1, "%.4f", t.phiDeg[k]);
    pullText(2, 6 + k);
  });
  drawElementEnergy(
      t.energy, t.energyRatio,
      "The volume of the ideal hyperbolic 4-simplex over the tet; the ratio is to the regular tet's.");
  ImGui::Text("min sine %.4f   vol-length %.4f   radius ratio %.4f", t.minSine, t.volumeLength,
              t.radiusRatio);
  itemTooltip("Regular tet: min sine 2*sqrt(2)/3 = 0.9428, volume-length 1, radius ratio 3r/R 1.");
}

} // namespace

TetInspection inspectTet(const Snapshot3& s, int tet) {
  TetInspection r;
  if (!s.mesh || tet < 0 || std::size_t(tet) >= s.mesh->tets.size())
    return r;
  const TetMesh& m = *s.mesh;
  const auto& ids = m.tets[std::size_t(tet)];
  for (std::size_t i = 0; i < 4; ++i) {
    if (ids[i] >= m.points.size())
      return r; // a broken mesh: nothing to show rather than a crash
    r.vertices[i] = ids[i];
    r.positions[i] = m.points[ids[i]];
    r.boundary[i] = ids[i] < m.boundary.size() && m.boundary[ids[i]] != 0;
  }
  const auto& p = r.positions;
  const std::array<double, 10> angles = idealSimplexAngles(p[0], p[1], p[2], p[3]);
  for (std::size_t k = 0; k < 6; ++k)
    r.dihedralDeg[k] = degrees(angles[k]);
  for (std::size_t k = 0; k < 4; ++k)
    r.phiDeg[k] = degrees(angles[6 + k]);
  const TetEnergyGradient g = tetEnergyGradient(p[0], p[1], p[2], p[3]);
  r.energy = g.energy;
  r.energyRatio = g.energy / kTetEnergyMax;
  r.gradient = g.grad;
  // Each angle's share of the gradient (TetInspection::pull).
  double squared = 0.0;
  for (const auto& v : g.grad)
    squared += glm::dot(v, v);
  double scale = 0.0;
  for (std::size_t i = 0; i < 4; ++i)
    for (std::size_t j = i + 1; j < 4; ++j)
      scale = std::max(scale, glm::length(p[i] - p[j]));
  if (squared > 0.0 && scale > 0.0) {
    const double h = 1e-6 * scale;
    std::array<double, 10> along{};
    for (std::size_t i = 0; i < 4; ++i)
      for (int axis = 0; axis < 3; ++axis) {
        auto moved = [&](double d) {
          std::array<glm::dvec3, 4> q = p;
          q[i][axis] += d;
          return idealSimplexAngles(q[0], q[1], q[2], q[3]);
        };
        const auto plus = moved(h), minus = moved(-h);
        for (std::size_t k = 0; k < 10; ++k)
          along[k] += -std::numbers::pi / 3.0 * (plus[k] - minus[k]) / (2.0 * h) * g.grad[i][axis];
      }
    for (std::size_t k = 0; k < 10; ++k) {
      r.pull[k] = along[k] / squared;
      if (r.strongestPull < 0 || r.pull[k] > r.pull[std::size_t(r.strongestPull)])
        r.strongestPull = int(k);
    }
  }
  const TetQuality q = tetQuality(p[0], p[1], p[2], p[3]);
  r.minSine = q.minSine;
  r.volumeLength = q.volumeLength;
  r.radiusRatio = q.radiusRatio;
  r.tet = tet;
  r.valid = true;
  return r;
}

bool drawInspectorPanel3(const Snapshot3* s, ViewSettings3& view, ItemRect* fieldRect) {
  return drawInspector(
      kLabels, s && s->mesh ? int(s->mesh->tets.size()) : 0, view.selectedTet, view.showGradients, fieldRect,
      [&](int tet) { return s ? inspectTet(*s, tet) : TetInspection{}; }, drawTet);
}

} // namespace vdt::ui
