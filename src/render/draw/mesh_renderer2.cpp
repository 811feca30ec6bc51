#include "render/draw/mesh_renderer2.h"

#include "render/draw/color_bar.h"
#include "render/draw/picture_frame.h"
#include "render/draw/screen_overlay.h"
#include "render/draw/screen_text.h"
#include "render/gl/gl_helpers.h"
#include "render/gl/gl_loader.h"
#include "render/gl/gl_objects.h"
#include "render/gl/shader_program.h"
#include "render/view/picture_layout.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace vdt::render {

// It owns GL objects (or a thread): never copied.
static_assert(!std::is_copy_constructible_v<MeshRenderer2> && !std::is_copy_assignable_v<MeshRenderer2>);
namespace {

// Texture units besides the colour map's (kColorMapUnit, 0).
constexpr int kPositionsUnit = 1;
constexpr int kValuesUnit = 2;

using Edge = std::array<std::uint32_t, 2>;

// A buffer of per-instance vertex-index pairs (edges) or single indices
// (dots), with its vertex array.
struct InstanceList {
  GlVertexArray vao;
  GlBuffer vbo;
  GLsizei count = 0;

  explicit InstanceList(int components) {
    glBindVertexArray(vao.id());
    glBindBuffer(GL_ARRAY_BUFFER, vbo.id());
    glEnableVertexAttribArray(0);
    glVertexAttribIPointer(0, components, GL_UNSIGNED_INT, 0, nullptr);
    glVertexAttribDivisor(0, 1);
    glBindVertexArray(0);
  }
  template <class T> void upload(const std::vector<T>& data) {
    glBindBuffer(GL_ARRAY_BUFFER, vbo.id());
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(data.size() * sizeof(T)), data.data(),
                 GL_DYNAMIC_DRAW);
    count = static_cast<GLsizei>(data.size());
  }
};

// Each edge once, as (smaller, larger) vertex index: bucketed by the smaller
// end (a counting sort, linear in the mesh size), then deduplicated within
// each bucket, which holds about six entries. This runs after every flip
// in the live view, where sorting all 3T pairs would cost a frame at 10^5
// vertices.
std::vector<Edge> uniqueEdges(const std::vector<std::array<std::uint32_t, 3>>& triangles,
                              std::size_t vertexCount) {
  std::vector<std::uint32_t> start(vertexCount + 1, 0);
  for (const auto& t : triangles)
    for (std::size_t i = 0; i < 3; ++i)
      ++start[std::min(t[i], t[(i + 1) % 3]) + 1];
  for (std::size_t v = 0; v < vertexCount; ++v)
    start[v + 1] += start[v];
  std::vector<std::uint32_t> other(start.back());
  std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
  for (const auto& t : triangles)
    for (std::size_t i = 0; i < 3; ++i) {
      const std::uint32_t a = t[i], b = t[(i + 1) % 3];
      other[fill[std::min(a, b)]++] = std::max(a, b);
    }
  std::vector<Edge> edges;
  edges.reserve(triangles.size() * 3 / 2 + 16);
  for (std::size_t v = 0; v < vertexCount; ++v) {
    const auto first = other.begin() + start[v], last = other.begin() + start[v + 1];
    std::sort(first, last);
    for (auto it = first; it != last; ++it)
      if (it == first || *it != *(it - 1))
        edges.push_back({static_cast<std::uint32_t>(v), *it});
  }
  return edges;
}

} // namespace

struct MeshRenderer2::Impl {
  // Programs.
  ShaderProgram fill{"mesh_fill.vert", "mesh_fill.frag"};
  ShaderProgram edges{"edges.vert", "edges.frag"};
  ShaderProgram dots{"points.vert", "points.frag"};
  ScreenLayer screen;

  // GPU data.
  ColorMapTexture colorMap;
  GlBuffer positionsVbo;
  GlTexture positionsTex;
  GlBuffer indexEbo;
  GlVertexArray fillVao;
  GlBuffer valuesVbo;
  GlTexture valuesTex;
  InstanceList edgeList{2};
  InstanceList flippedList{2};
  InstanceList highlightList{2};
  InstanceList fixedList{1};

  // What is uploaded.
  bool uploaded = false;
  std::uint64_t connectivityVersion = 0, positionsVersion = 0;
  int iteration = 0;
  double energy = 0.0;
  std::size_t vertexCount = 0, triangleCount = 0;
  glm::dvec2 origin{0.0};
  Box2 box;
  std::vector<std::array<std::uint32_t, 3>> triangles; // for the highlight outline
  int highlighted = -1;
  std::array<std::vector<float>, kQuantity2Count> values;
  std::array<std::optional<std::pair<float, float>>, kQuantity2Count> ranges;
  bool valuesDirty = true;
  int valuesQuantity = -1;
  UploadCounters counters;

  Impl() {
    glBindVertexArray(fillVao.id());
    glBindBuffer(GL_ARRAY_BUFFER, positionsVbo.id());
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, nullptr);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, indexEbo.id());
    glBindVertexArray(0);

    // Buffer textures need storage before they are attached on some drivers.
    for (GLuint vbo : {positionsVbo.id(), valuesVbo.id()}) {
      glBindBuffer(GL_TEXTURE_BUFFER, vbo);
      uploadDynamic<float>(GL_TEXTURE_BUFFER, {});
    }
    glBindTexture(GL_TEXTURE_BUFFER, positionsTex.id());
    glTexBuffer(GL_TEXTURE_BUFFER, GL_RG32F, positionsVbo.id());
    glBindTexture(GL_TEXTURE_BUFFER, valuesTex.id());
    glTexBuffer(GL_TEXTURE_BUFFER, GL_R32F, valuesVbo.id());
    glBindTexture(GL_TEXTURE_BUFFER, 0);
    glBindBuffer(GL_TEXTURE_BUFFER, 0);
    checkGl("MeshRenderer2 setup");
  }

  void uploadConnectivity(const MeshState2& s) {
    for (const auto& t : s.triangles)
      for (std::uint32_t v : t)
        if (v >= s.positions.size())
          throw std::invalid_argument("MeshRenderer2: a triangle names vertex " + std::to_string(v) + " of " +
                                      std::to_string(s.positions.size()));
    triangles = s.triangles;
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, indexEbo.id());
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(triangles.size() * sizeof(triangles[0])),
                 triangles.data(), GL_STATIC_DRAW);
    edgeList.upload(uniqueEdges(triangles, s.positions.size()));
    std::vector<std::uint32_t> fixed;
    for (std::size_t v = 0; v < s.fixed.size() && v < s.positions.size(); ++v)
      if (s.fixed[v])
        fixed.push_back(static_cast<std::uint32_t>(v));
    fixedList.upload(fixed);
    highlighted = -2; // re-upload the outline
    triangleCount = triangles.size();
    ++counters.connectivity;
  }

  void uploadPositions(const MeshState2& s, bool newOrigin) {
    box = Box2::of(s.positions);
    if (newOrigin || s.positions.size() != vertexCount)
      origin = box.empty() ? glm::dvec2(0.0) : box.center();
    std::vector<float> xy(s.positions.size() * 2);
    for (std::size_t i = 0; i < s.positions.size(); ++i) {
      xy[2 * i] = static_cast<float>(s.positions[i].x - origin.x);
      xy[2 * i + 1] = static_cast<float>(s.positions[i].y - origin.y);
    }
    glBindBuffer(GL_ARRAY_BUFFER, positionsVbo.id());
    if (s.positions.size() == vertexCount && uploaded)
      glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(xy.size() * sizeof(float)), xy.data());
    else
      uploadDynamic<float>(GL_ARRAY_BUFFER, xy);
    vertexCount = s.positions.size();
    ++counters.positions;
  }

  void takeValues(const MeshState2& s) {
    const std::vector<float>* sources[kQuantity2Count] = {&s.energyRatio, &s.minAngleDeg, &s.radiusRatio};
    for (int q = 0; q < kQuantity2Count; ++q) {
      auto& v = values[static_cast<std::size_t>(q)];
      v = *sources[q];
      // A missing value shows as "not a number" (grey), not as a neighbour's.
      v.resize(s.triangles.size(), std::numeric_limits<float>::quiet_NaN());
      ranges[static_cast<std::size_t>(q)] = finiteRange<float>(v);
    }
    valuesDirty = true;
  }

  void uploadValues(int q) {
    const auto& v = values[static_cast<std::size_t>(q)];
    glBindBuffer(GL_TEXTURE_BUFFER, valuesVbo.id());
    uploadDynamic<float>(GL_TEXTURE_BUFFER, v);
    glBindBuffer(GL_TEXTURE_BUFFER, 0);
    valuesDirty = false;
    valuesQuantity = q;
    ++counters.values;
  }

  std::pair<float, float> displayRange(const Style2& style) const {
    const ValueRange& r = style.range();
    return colorRange(r.automatic, r.lo, r.hi, ranges[static_cast<std::size_t>(style.quantity)]);
  }

  void setViewUniforms(const ShaderProgram& p, const View2& view, int width, int height) const {
    const glm::dvec2 offset = origin - view.center;
    glUniform2f(p.uniform("uOffset"), static_cast<float>(offset.x), static_cast<float>(offset.y));
    glUniform1f(p.uniform("uPixelsPerUnit"), static_cast<float>(view.pixelsPerUnit));
    glUniform2f(p.uniform("uHalfViewport"), 0.5f * static_cast<float>(width),
                0.5f * static_cast<float>(height));
  }

  void drawEdges(const InstanceList& list, const View2& view, int width, int height, float widthPx,
                 const glm::vec4& color, float fadeLength) {
    if (list.count == 0 || widthPx <= 0.0f)
      return;
    edges.use();
    setViewUniforms(edges, view, width, height);
    glUniform1i(edges.uniform("uPositions"), kPositionsUnit);
    glUniform1f(edges.uniform("uHalfWidth"), 0.5f * widthPx);
    glUniform1f(edges.uniform("uFadeLength"), fadeLength);
    setColorUniform(edges.uniform("uColor"), color);
    glBindVertexArray(list.vao.id());
    glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, list.count);
  }

  void drawMesh(const View2& view, const Style2& style, int width, int height) {
    glDisable(GL_DEPTH_TEST);
    glEnable(GL_BLEND);
    // Coverage blends colour; alpha stays 1 over an opaque background.
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    const float s = std::max(style.uiScale, 0.25f);
    const auto [lo, hi] = displayRange(style);
    const int q = static_cast<int>(style.quantity);
    if (valuesDirty || valuesQuantity != q)
      uploadValues(q);

    glActiveTexture(GL_TEXTURE0 + kColorMapUnit);
    glBindTexture(GL_TEXTURE_1D, colorMap.id());
    glActiveTexture(GL_TEXTURE0 + kPositionsUnit);
    glBindTexture(GL_TEXTURE_BUFFER, positionsTex.id());
    glActiveTexture(GL_TEXTURE0 + kValuesUnit);
    glBindTexture(GL_TEXTURE_BUFFER, valuesTex.id());
    glActiveTexture(GL_TEXTURE0);

    if (triangleCount > 0) {
      fill.use();
      setViewUniforms(fill, view, width, height);
      glUniform1i(fill.uniform("uValues"), kValuesUnit);
      glUniform1i(fill.uniform("uColorMap"), kColorMapUnit);
      glUniform1f(fill.uniform("uMapSize"), static_cast<float>(kColorMapSize));
      glUniform2f(fill.uniform("uRange"), lo, hi);
      setColorUniform(fill.uniform("uNanColor"), style.nanColor);
      glBindVertexArray(fillVao.id());
      glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(triangleCount * 3), GL_UNSIGNED_INT, nullptr);
    }
    if (style.showEdges)
      drawEdges(edgeList, view, width, height, style.edgeWidth * s, style.edgeColor,
                style.edgeFadeLength * s);
    if (style.showFlipped)
      drawEdges(flippedList, view, width, height, style.flippedWidth * s, style.flippedColor, 0.0f);

    const int h = style.highlightTriangle;
    if (h != highlighted) {
      std::vector<Edge> outline;
      if (h >= 0 && static_cast<std::size_t>(h) < triangles.size()) {
        const auto& t = triangles[static_cast<std::size_t>(h)];
        outline = {Edge{t[0], t[1]}, Edge{t[1], t[2]}, Edge{t[2], t[0]}};
      }
      highlightList.upload(outline);
      highlighted = h;
    }
    // A dark casing under the colour reads on any fill colour.
    drawEdges(highlightList, view, width, height, (style.highlightWidth + 2.0f) * s, style.edgeColor, 0.0f);
    drawEdges(highlightList, view, width, height, style.highlightWidth * s, style.highlightColor, 0.0f);

    if (style.showFixed && fixedList.count > 0 && style.fixedRadius > 0.0f) {
      dots.use();
      setViewUniforms(dots, view, width, height);
      glUniform1i(dots.uniform("uPositions"), kPositionsUnit);
      glUniform1f(dots.uniform("uRadius"), style.fixedRadius * s);
      glUniform1f(dots.uniform("uRim"), std::max(1.0f, std::round(s)));
      setColorUniform(dots.uniform("uColor"), style.fixedColor);
      setColorUniform(dots.uniform("uRimColor"), style.fixedRim);
      glBindVertexArray(fixedList.vao.id());
      glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, fixedList.count);
    }
    glBindVertexArray(0);
  }

  void buildLegend(OverlayGeometry& ui, const Style2& style, int width, int height) const {
    const UiMetrics m = uiMetrics2(style);
    const LegendLayout L = legendLayout2(style, width, height);
    const auto [lo, hi] = displayRange(style);
    appendText(ui, quantityLabel(style.quantity), L.labelPos, m.textScale, style.textColor);

    const auto bh = static_cast<float>(L.bar.height);
    const Ticks ticks = niceTicks(lo, hi, std::clamp(static_cast<int>(bh / (8.0f * m.textHeight)), 2, 8));
    const bool automatic = style.range().automatic;
    BarLabels labels;
    if (automatic) {
      // The ends of a range taken from the data are worth reading off; nice
      // ticks too close to them make way.
      labels.emplace_back(lo, formatTick(lo, ticks.decimals + 1));
      labels.emplace_back(hi, formatTick(hi, ticks.decimals + 1));
    }
    addTickLabels(labels, ticks, L, m, lo, hi, automatic);
    const RangeOverflow overflow = rangeOverflow(ranges[static_cast<std::size_t>(style.quantity)], lo, hi);
    appendColorBar(ui, L, m, lo, hi, overflow, labels, style.textColor);
  }

  std::string defaultTitle() const { return defaultTitle2(iteration, energy, vertexCount, triangleCount); }

  void draw(const View2& view, const Style2& style, int width, int height) {
    drawPicture(*this, view, style, uploaded, uiMetrics2(style), width, height);
    checkGl("MeshRenderer2::draw");
  }
};

MeshRenderer2::MeshRenderer2() : impl_(std::make_unique<Impl>()) {}
MeshRenderer2::~MeshRenderer2() = default;

void MeshRenderer2::update(const MeshState2& s) {
  Impl& d = *impl_;
  const bool first = !d.uploaded;
  const bool connectivity = first || s.connectivityVersion != d.connectivityVersion ||
                            s.triangles.size() != d.triangleCount || s.positions.size() != d.vertexCount;
  const bool positions =
      first || s.positionsVersion != d.positionsVersion || s.positions.size() != d.vertexCount;
  const bool any = connectivity || positions || s.iteration != d.iteration || s.energy != d.energy;
  if (!any)
    return;
  if (connectivity)
    d.uploadConnectivity(s); // validates before anything is replaced
  if (positions)
    d.uploadPositions(s, connectivity);
  d.takeValues(s);
  std::vector<Edge> flipped;
  for (const auto& e : s.flippedEdges)
    if (e[0] < s.positions.size() && e[1] < s.positions.size())
      flipped.push_back(e);
  d.flippedList.upload(flipped);
  ++d.counters.flipped;
  d.connectivityVersion = s.connectivityVersion;
  d.positionsVersion = s.positionsVersion;
  d.iteration = s.iteration;
  d.energy = s.energy;
  d.uploaded = true;
  checkGl("MeshRenderer2::update");
}

void MeshRenderer2::invalidate() {
  impl_->uploaded = false;
}

void MeshRenderer2::draw(const View2& view, const Style2& style, int width, int height) {
  impl_->draw(view, style, width, height);
}

const UploadCounters& MeshRenderer2::uploads() const {
  return impl_->counters;
}
std::size_t MeshRenderer2::edgeCount() const {
  return static_cast<std::size_t>(impl_->edgeList.count);
}
Box2 MeshRenderer2::bounds() const {
  return impl_->box;
}
std::optional<std::pair<float, float>> MeshRenderer2::dataRange(Quantity2 q) const {
  return impl_->ranges[static_cast<std::size_t>(q)];
}
std::pair<float, float> MeshRenderer2::displayRange(const Style2& style) const {
  return impl_->displayRange(style);
}

} // namespace vdt::render
