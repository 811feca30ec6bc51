#include "app/gui/overlay_marks.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace vdt {

void drawArrow(ImDrawList* dl, ImVec2 from, ImVec2 to, ImU32 colour) {
  dl->AddLine(from, to, colour, 2.5f);
  const glm::dvec2 d(double(to.x - from.x), double(to.y - from.y));
  const double len = glm::length(d);
  if (len < 4.0)
    return;
  const glm::dvec2 u = d / len, n(-u.y, u.x);
  auto at = [&](double back, double side) {
    return ImVec2(float(double(to.x) - u.x * back + n.x * side),
                  float(double(to.y) - u.y * back + n.y * side));
  };
  dl->AddTriangleFilled(to, at(10, 5), at(10, -5), colour);
}

void drawLabel(ImDrawList* dl, ImVec2 at, const std::string& text) {
  dl->AddText(ImVec2(at.x + 1.0f, at.y + 1.0f), IM_COL32(0, 0, 0, 255), text.c_str());
  dl->AddText(at, IM_COL32(255, 255, 255, 255), text.c_str());
}

void drawGainLabels(ImDrawList* dl, std::vector<GainLabel> labels, std::size_t most) {
  std::stable_sort(labels.begin(), labels.end(), [](const GainLabel& x, const GainLabel& y) {
    return std::abs(x.gain) > std::abs(y.gain);
  });
  std::vector<ImVec4> taken; // min x, min y, max x, max y
  for (const GainLabel& l : labels) {
    if (taken.size() >= most)
      break;
    char text[32];
    std::snprintf(text, sizeof text, "%+.2e", double(l.gain));
    const ImVec2 size = ImGui::CalcTextSize(text);
    const ImVec2 at(l.at.x + 3.0f, l.at.y - size.y - 2.0f);
    const ImVec4 box(at.x, at.y, at.x + size.x, at.y + size.y);
    if (std::any_of(taken.begin(), taken.end(), [&](const ImVec4& o) {
          return box.x < o.z && o.x < box.z && box.y < o.w && o.y < box.w;
        }))
      continue;
    taken.push_back(box);
    drawLabel(dl, at, text);
  }
}

void drawVertexMove(ImDrawList* dl, ImVec2 from, ImVec2 to, const std::string& label) {
  dl->AddCircle(from, 7.0f, IM_COL32(40, 40, 40, 255), 16, 2.0f);
  dl->AddLine(from, to, kMarkColour, 2.0f);
  dl->AddCircleFilled(to, 5.0f, kMarkColour);
  drawLabel(dl, ImVec2(to.x + 9.0f, to.y - 9.0f), label);
}

std::string vertexMoveLabel(unsigned vertex, std::size_t verticesDone, bool moved, bool dragged,
                            double energyChange) {
  char label[96];
  if (dragged) {
    if (std::isnan(energyChange))
      std::snprintf(label, sizeof label, "vertex %u dragged", vertex);
    else
      std::snprintf(label, sizeof label, "vertex %u dragged, dE %+.2e", vertex, energyChange);
    return label;
  }
  std::snprintf(label, sizeof label, "vertex %u (%zu done)%s", vertex, verticesDone,
                moved ? "" : ", not moved");
  return label;
}

} // namespace vdt
