#include "ui/panels/panel_inspector3.h"

#include "core/tet/quality3.h"
#include "core/tet/tet_numbering.h"
#include "optim/energy/tet_energy.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace vdt::ui {

namespace {

double degrees(double radians) {
  return radians * (180.0 / std::numbers::pi);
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
  const TetQuality q = tetQuality(p[0], p[1], p[2], p[3]);
  r.minSine = q.minSine;
  r.volumeLength = q.volumeLength;
  r.radiusRatio = q.radiusRatio;
  r.tet = tet;
  r.valid = true;
  return r;
}

bool drawInspectorPanel3(const Snapshot3* s, ViewSettings3& view, ItemRect* fieldRect) {
  const int count = s && s->mesh ? int(s->mesh->tets.size()) : 0;
  ImGui::SetNextItemWidth(ImGui::CalcTextSize("00000000").x + 2.0f * ImGui::GetFrameHeight());
  if (ImGui::InputInt("tet", &view.selectedTet))
    view.selectedTet = std::clamp(view.selectedTet, -1, count - 1);
  if (fieldRect)
    *fieldRect = lastFrameRect("tet");
  itemTooltip("Click a tet in the view, or type its index (-1: none).");
  ImGui::SameLine();
  ImGui::Checkbox("gradient arrows", &view.showGradients);

  const TetInspection t = s ? inspectTet(*s, view.selectedTet) : TetInspection{};
  if (!t.valid) {
    ImGui::TextDisabled("none selected - click a tet");
    return false;
  }
  const ImGuiTableFlags flags =
      ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV | ImGuiTableFlags_SizingFixedFit;
  // Two narrow tables rather than one wide one: the panel is a side column.
  if (ImGui::BeginTable("##tetvertices", 2, flags)) {
    ImGui::TableSetupColumn("vertex");
    ImGui::TableSetupColumn("x, y, z");
    ImGui::TableHeadersRow();
    for (std::size_t i = 0; i < 4; ++i) {
      ImGui::TableNextRow();
      ImGui::TableSetColumnIndex(0);
      ImGui::Text("%zu: %u%s", i, t.vertices[i], t.boundary[i] ? " hull" : "");
      ImGui::TableSetColumnIndex(1);
      ImGui::Text("%.5g, %.5g, %.5g", t.positions[i].x, t.positions[i].y, t.positions[i].z);
    }
    ImGui::EndTable();
  }
  if (ImGui::BeginTable("##tetgradients", 3, flags)) {
    ImGui::TableSetupColumn("vertex");
    ImGui::TableSetupColumn("dE/dp");
    ImGui::TableSetupColumn("length");
    ImGui::TableHeadersRow();
    for (std::size_t i = 0; i < 4; ++i) {
      ImGui::TableNextRow();
      ImGui::TableSetColumnIndex(0);
      ImGui::Text("%zu", i);
      ImGui::TableSetColumnIndex(1);
      const glm::dvec3& g = t.gradient[i];
      ImGui::Text("%.3g, %.3g, %.3g", g.x, g.y, g.z);
      ImGui::TableSetColumnIndex(2);
      ImGui::Text("%.3g", glm::length(g));
    }
    ImGui::EndTable();
  }
  // The 10 angles of the ideal 4-simplex: the energy is 4π²/3 − (π/3)·Σ.
  if (ImGui::BeginTable("##tetangles", 4, flags)) {
    ImGui::TableSetupColumn("edge");
    ImGui::TableSetupColumn("dihedral (deg)");
    ImGui::TableSetupColumn("face");
    ImGui::TableSetupColumn("phi (deg)");
    ImGui::TableHeadersRow();
    for (std::size_t k = 0; k < 6; ++k) {
      ImGui::TableNextRow();
      ImGui::TableSetColumnIndex(0);
      ImGui::Text("%d%d", kEdgeVertex[k][0], kEdgeVertex[k][1]);
      ImGui::TableSetColumnIndex(1);
      ImGui::Text("%.4f", t.dihedralDeg[k]);
      if (k < 4) {
        ImGui::TableSetColumnIndex(2);
        ImGui::Text("opp. %zu", k);
        ImGui::TableSetColumnIndex(3);
        ImGui::Text("%.4f", t.phiDeg[k]);
      }
    }
    ImGui::EndTable();
  }
  ImGui::Text("energy %.10f   ratio %.6f", t.energy, t.energyRatio);
  itemTooltip(
      "The volume of the ideal hyperbolic 4-simplex over the tet; the ratio is to the regular tet's.");
  ImGui::Text("min sine %.4f   vol-length %.4f   radius ratio %.4f", t.minSine, t.volumeLength,
              t.radiusRatio);
  itemTooltip("Regular tet: min sine 2*sqrt(2)/3 = 0.9428, volume-length 1, radius ratio 3r/R 1.");
  return true;
}

} // namespace vdt::ui
