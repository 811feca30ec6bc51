#include "ui/widgets/half_space_picture.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <span>
#include <vector>

namespace vdt::ui {

ImVec2 halfSpaceProject(const HalfSpaceCamera& camera, const glm::dvec3& p, float* depth) {
  const double yaw = camera.yawDeg * std::numbers::pi / 180.0,
               pitch = camera.pitchDeg * std::numbers::pi / 180.0;
  // The picture's centre: the middle of the circle, a little above the plane.
  const glm::dvec3 q{p.x, p.y, p.z - 0.55};
  const double x = std::cos(yaw) * q.x + std::sin(yaw) * q.y;
  const double toward = -std::sin(yaw) * q.x + std::cos(yaw) * q.y; // horizontal, away from the eye
  // The eye looks along +toward, tilted down by the pitch: up on the screen
  // is (toward sin p, z cos p), and nearness is minus the distance along the view.
  const double y = std::sin(pitch) * toward + std::cos(pitch) * q.z;
  if (depth)
    *depth = float(-std::cos(pitch) * toward + std::sin(pitch) * q.z);
  return {float(x), float(-y)};
}

namespace {

struct Fill {
  std::vector<ImVec2> points;
  float depth;
  ImU32 colour;
};

} // namespace

void drawHalfSpacePicture(const char* id, const IdealTetrahedron& t, const unsigned (&vertices)[3],
                          HalfSpaceCamera& camera, ImVec2 size) {
  const ImVec2 avail = ImGui::GetContentRegionAvail();
  if (size.x <= 0.0f)
    size.x = std::max(avail.x, 80.0f);
  if (size.y <= 0.0f)
    size.y = std::max(avail.y, 80.0f);
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  ImGui::InvisibleButton(id, size);
  if (ImGui::IsItemActive() && ImGui::IsMouseDragging(ImGuiMouseButton_Left, 0.0f)) {
    const ImVec2 d = ImGui::GetIO().MouseDelta;
    camera.yawDeg -= 0.5f * d.x;
    camera.pitchDeg = std::clamp(camera.pitchDeg + 0.5f * d.y, 3.0f, 89.0f);
  }
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip(
        "The ideal tetrahedron over this triangle (upper half-space model): its vertices are the\n"
        "triangle's three and the point at infinity; its faces the three vertical walls and the\n"
        "hemisphere over the circumcircle. The angle between two walls is the triangle's angle,\n"
        "and its hyperbolic volume Lambda(a) + Lambda(b) + Lambda(c) is the triangle's energy.\n"
        "Drag to turn it.");

  ImDrawList* draw = ImGui::GetWindowDrawList();
  const ImVec2 end(origin.x + size.x, origin.y + size.y);
  draw->AddRectFilled(origin, end, IM_COL32(22, 24, 30, 255));
  draw->PushClipRect(origin, end, true);
  // The circle's diameter and the walls' height, with room for the labels.
  const float scale = std::min(size.x / 2.7f, size.y / 2.5f);
  const ImVec2 centre(origin.x + 0.5f * size.x, origin.y + 0.52f * size.y);
  auto screen = [&](const glm::dvec3& p, float* depth = nullptr) {
    const ImVec2 s = halfSpaceProject(camera, p, depth);
    return ImVec2(centre.x + scale * s.x, centre.y + scale * s.y);
  };
  auto polyline = [&](const std::vector<glm::dvec3>& line, ImU32 colour, float width) {
    std::vector<ImVec2> pts;
    pts.reserve(line.size());
    for (const auto& p : line)
      pts.push_back(screen(p));
    draw->AddPolyline(pts.data(), int(pts.size()), colour, ImDrawFlags_None, width);
  };

  // The plane, the circle and the hemisphere's grid, behind everything.
  for (const auto& line : t.hemisphere)
    polyline(line, IM_COL32(120, 130, 150, 70), 1.0f);
  polyline(t.circumcircle, IM_COL32(200, 200, 210, 160), 1.5f);
  const glm::dvec3 v3[3] = {{t.vertices[0].x, t.vertices[0].y, 0.0},
                            {t.vertices[1].x, t.vertices[1].y, 0.0},
                            {t.vertices[2].x, t.vertices[2].y, 0.0}};
  draw->AddTriangleFilled(screen(v3[0]), screen(v3[1]), screen(v3[2]), IM_COL32(190, 190, 200, 110));

  // The faces, far to near: the floor on the hemisphere and the walls.
  std::vector<Fill> fills;
  auto addFill = [&](std::span<const glm::dvec3> corners, ImU32 colour) {
    Fill f{{}, 0.0f, colour};
    for (const auto& p : corners) {
      float d = 0.0f;
      f.points.push_back(screen(p, &d));
      f.depth += d / float(corners.size());
    }
    fills.push_back(std::move(f));
  };
  for (const auto& tri : t.floor)
    addFill(tri, IM_COL32(70, 140, 230, 120));
  for (const auto& arc : t.arcs)
    for (std::size_t k = 0; k + 1 < arc.size(); ++k) {
      const glm::dvec3 a = arc[k], b = arc[k + 1];
      const std::array<glm::dvec3, 4> quad{a, b, {b.x, b.y, t.top}, {a.x, a.y, t.top}};
      addFill(quad, IM_COL32(240, 150, 60, 55));
    }
  std::sort(fills.begin(), fills.end(), [](const Fill& a, const Fill& b) { return a.depth < b.depth; });
  // Without anti-aliasing: the fringes of neighbouring translucent pieces
  // would add up to seams across the faces.
  const ImDrawListFlags flags = draw->Flags;
  draw->Flags &= ~ImDrawListFlags_AntiAliasedFill;
  for (const Fill& f : fills)
    draw->AddConvexPolyFilled(f.points.data(), int(f.points.size()), f.colour);
  draw->Flags = flags;

  // The edges: three arcs on the hemisphere, three vertical edges to infinity.
  for (const auto& arc : t.arcs)
    polyline(arc, IM_COL32(255, 170, 80, 255), 2.0f);
  const char* names[3] = {"a", "b", "c"};
  for (int i = 0; i < 3; ++i) {
    const glm::dvec3 foot = v3[i], head{foot.x, foot.y, t.top};
    draw->AddLine(screen(foot), screen(head), IM_COL32(235, 235, 240, 255), 2.0f);
    draw->AddCircleFilled(screen(foot), 3.5f, IM_COL32(255, 255, 255, 255));
    char label[64];
    std::snprintf(label, sizeof label, "%s (%u): %.1f deg, Lambda %.3f", names[i], vertices[i],
                  t.angles[std::size_t(i)] * 180.0 / std::numbers::pi, t.lambda[std::size_t(i)]);
    const ImVec2 at = screen({foot.x, foot.y, 0.8 * t.top});
    draw->AddText(ImVec2(at.x + 4.0f, at.y), IM_COL32(255, 255, 255, 230), label);
  }
  const ImVec2 up = screen({v3[0].x, v3[0].y, t.top});
  draw->AddText(ImVec2(up.x + 4.0f, up.y), IM_COL32(200, 200, 210, 200), "to infinity");
  draw->PopClipRect();
}

} // namespace vdt::ui
