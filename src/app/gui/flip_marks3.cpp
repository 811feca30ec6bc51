#include "app/gui/flip_marks3.h"

#include "app/gui/overlay_marks.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace vdt {

void FlipMarks3::show(const SnapshotPtr3& snapshot) {
  if (snapshot == of_)
    return;
  std::vector<Shown>& current = marks_.next(snapshot && of_ && snapshot->iteration > of_->iteration);
  of_ = snapshot;
  if (!snapshot || !snapshot->mesh)
    return;
  const std::vector<glm::dvec3>& p = snapshot->mesh->points;
  for (const FlipMark3& f : snapshot->flips)
    if (f.edge[0] < p.size() && f.edge[1] < p.size())
      current.push_back({p[f.edge[0]], p[f.edge[1]], f.gain, f.removed});
}

void FlipMarks3::draw(ImDrawList* dl, bool playing, const Project& toScreen, const Keeps& kept) const {
  // The edges the view keeps, in window coordinates.
  auto line = [&](const Shown& f, ImVec2& a, ImVec2& b) {
    if (!kept(0.5 * (f.a + f.b)))
      return false;
    const auto pa = toScreen(f.a), pb = toScreen(f.b);
    if (!pa || !pb)
      return false;
    a = *pa;
    b = *pb;
    return true;
  };
  ImVec2 a, b;
  const std::vector<Shown>& current = marks_.current();
  if (playing)
    for (std::size_t age = 0; age < marks_.recent().size(); ++age)
      for (const Shown& f : marks_.recent()[age])
        if (line(f, a, b))
          dl->AddLine(a, b, fadedFlipColour(age), f.removed ? 1.0f : 2.0f);
  std::vector<std::size_t> labelled;
  for (std::size_t i = 0; i < current.size(); ++i) {
    const Shown& f = current[i];
    if (!line(f, a, b))
      continue;
    // A dark casing under the colour reads on any face colour.
    const float width = f.removed ? 1.25f : 2.5f;
    dl->AddLine(a, b, IM_COL32(0, 0, 0, 140), width + 2.0f);
    dl->AddLine(a, b, kFlipColour, width);
    if (std::isfinite(f.gain))
      labelled.push_back(i);
  }
  // The largest gains by size first; ties by order made, so a picture is
  // the same every time.
  std::sort(labelled.begin(), labelled.end(), [&](std::size_t x, std::size_t y) {
    const float gx = std::abs(current[x].gain), gy = std::abs(current[y].gain);
    return gx != gy ? gx > gy : x < y;
  });
  // A label that would cover one already drawn (a larger gain's) is left
  // out: two gains on top of each other read as neither.
  std::vector<ImVec4> taken; // min x, min y, max x, max y
  for (std::size_t k = 0; k < labelled.size() && taken.size() < kLabels; ++k) {
    const Shown& f = current[labelled[k]];
    const auto mid = toScreen(0.5 * (f.a + f.b));
    if (!mid)
      continue;
    char text[32];
    std::snprintf(text, sizeof text, "%+.2e", double(f.gain));
    const ImVec2 size = ImGui::CalcTextSize(text);
    const ImVec2 at(mid->x + 3.0f, mid->y - size.y - 2.0f); // above and right of the edge's middle
    const ImVec4 box(at.x, at.y, at.x + size.x, at.y + size.y);
    if (std::any_of(taken.begin(), taken.end(), [&](const ImVec4& o) {
          return box.x < o.z && o.x < box.z && box.y < o.w && o.y < box.w;
        }))
      continue;
    taken.push_back(box);
    drawLabel(dl, at, text);
  }
}

} // namespace vdt
