#include "app/gui/flip_marks3.h"

#include "app/gui/overlay_marks.h"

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
  std::vector<GainLabel> labels;
  for (const Shown& f : current) {
    if (!line(f, a, b))
      continue;
    // A dark casing under the colour reads on any face colour.
    const float width = f.removed ? 1.25f : 2.5f;
    dl->AddLine(a, b, IM_COL32(0, 0, 0, 140), width + 2.0f);
    dl->AddLine(a, b, kFlipColour, width);
    if (const auto mid = toScreen(0.5 * (f.a + f.b)); mid && std::isfinite(f.gain))
      labels.push_back({*mid, f.gain});
  }
  drawGainLabels(dl, std::move(labels), kLabels);
}

} // namespace vdt
