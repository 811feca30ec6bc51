#include "render/draw/mesh_renderer3.h"

#include "render/draw/color_bar.h"
#include "render/draw/picture_frame.h"
#include "render/draw/screen_overlay.h"
#include "render/draw/screen_text.h"
#include "render/draw/tet_geometry_builder3.h"
#include "render/gl/gl_helpers.h"
#include "render/gl/gl_loader.h"
#include "render/gl/gl_objects.h"
#include "render/gl/shader_program.h"
#include "render/view/style2.h"
#include "render/view/ticks.h"

#include <glm/ext/matrix_transform.hpp>
#include <glm/geometric.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <type_traits>
#include <vector>

namespace vdt::render {

// It owns GL objects (or a thread): never copied.
static_assert(!std::is_copy_constructible_v<MeshRenderer3> && !std::is_copy_assignable_v<MeshRenderer3>);
namespace {

std::string defaultTitle3(std::size_t vertices, std::size_t tets, std::size_t shown) {
  char text[160];
  std::snprintf(text, sizeof text, "%zu vertices, %zu tets (%zu shown)", vertices, tets, shown);
  return text;
}

// Text reading upwards (turned 90 degrees counter-clockwise) in the box
// whose top-left corner is topLeft: glyph tops face left. The glyphs are
// rectangles, so they stay rectangles on whole pixels.
void appendUpwardText(OverlayGeometry& out, const std::string& text, glm::vec2 topLeft, float scale,
                      const glm::vec4& color) {
  OverlayGeometry flat;
  appendText(flat, text, {0.0f, 0.0f}, scale, color);
  const glm::vec2 start{topLeft.x, topLeft.y + textWidth(text, scale)}; // where the text begins
  const auto& v = flat.vertices();
  auto turn = [&](const OverlayVertex& p) { return glm::vec2(start.x + p.y, start.y - p.x); };
  for (std::size_t i = 0; i + 2 < v.size(); i += 3)
    out.addTriangle(turn(v[i]), turn(v[i + 1]), turn(v[i + 2]), color);
}

} // namespace

UiMetrics uiMetrics3(const Style3& style) {
  Style2 s;
  s.uiScale = style.uiScale;
  s.textScale = style.textScale;
  return uiMetrics2(s);
}

LegendLayout legendLayout3(const Style3& style, int width, int height) {
  // The 2D legend's proportions (picture_layout.cpp), with the quantity's name
  // written upwards right of the tick labels, as plot libraries do: a long
  // name costs height (there is plenty beside a bar) rather than width.
  if (!style.showLegend)
    return hiddenLegend(width, height);
  const UiMetrics m = uiMetrics3(style);
  const float w = static_cast<float>(width), h = static_cast<float>(height);
  // Room for labels such as "70.5", "0.853", "-0.25" without depending on
  // the data, so the mesh does not move when the range changes.
  const LegendSizes z = legendSizes(m, style.uiScale, "-0.000", style.quantityName);
  const float inner = z.barWidth + z.tickLength + m.gap + z.labelWidth + m.gap + m.textHeight;
  const float columnWidth = inner + 2.0f * m.margin;
  LegendLayout L{};
  L.column = {w - columnWidth, 0.0, columnWidth, h};
  const float ends = z.markerHeight + m.gap; // room for an out-of-range marker at each end
  // Below the title line, as in 2D (picture_layout.cpp).
  const float top = style.showTitle ? m.margin + m.textHeight + m.gap : m.margin;
  const float available = std::max(h - top - m.margin - 2.0f * ends, 10.0f);
  const float barHeight = std::round(std::min(0.6f * h, available));
  const float barX = std::round(w - m.margin - inner);
  const float barY = std::round(std::max((h - barHeight) * 0.5f, top + ends));
  placeLegendBar(L, z, m, barX, barY, barHeight);
  // The top-left corner of the box the upright name fills (textHeight wide,
  // nameWidth high), centred on the bar.
  L.labelPos = {L.labelX + z.labelWidth + m.gap, std::round(barY + 0.5f * (barHeight - z.nameWidth))};
  return L;
}

PixelRect meshArea3(const Style3& style, int width, int height) {
  return meshAreaBeside(uiMetrics3(style), legendLayout3(style, width, height), style.showTitle,
                        style.showLegend, width, height);
}

View3 fitView3(const Box3& bounds, const Style3& style, int width, int height, double yawDeg,
               double pitchDeg) {
  View3 view;
  view.yawDeg = yawDeg;
  view.pitchDeg = std::clamp(pitchDeg, -View3::kMaxPitch, View3::kMaxPitch);
  view.fit(bounds, width, height, meshArea3(style, width, height), uiMetrics3(style).margin);
  return view;
}

struct MeshRenderer3::Impl {
  ShaderProgram fill{"mesh3_fill.vert", "mesh3_fill.frag"};
  ScreenLayer screen;
  ColorMapTexture colorMap;
  GlVertexArray vao;
  GlBuffer vbo;

  std::shared_ptr<const TetMesh> mesh = std::make_shared<const TetMesh>();
  std::shared_ptr<const TetNeighbours> neighbours = std::make_shared<const TetNeighbours>();
  std::shared_ptr<const std::vector<double>> values = std::make_shared<const std::vector<double>>();
  Box3 box;
  std::optional<std::pair<double, double>> range;
  bool hasMesh = false;

  // What the buffer is to hold: dirty when the mesh or the values changed
  // since the last build was asked for, `requested` its options.
  bool dirty = true;
  TetGeometryOptions requested;
  std::unique_ptr<TetGeometryBuilder3> builder; // null: built here, at draw
  // What the buffer holds.
  glm::dvec3 origin{0.0};
  std::size_t vertexCount = 0, shownTets = 0;
  std::uint64_t uploads = 0;

  Impl() {
    setVertexLayout(vao.id(), vbo.id(), static_cast<GLsizei>(sizeof(TetVertex3)),
                    {{3, GL_FLOAT, GL_FALSE, offsetof(TetVertex3, position)},
                     {3, GL_FLOAT, GL_FALSE, offsetof(TetVertex3, normal)},
                     {1, GL_FLOAT, GL_FALSE, offsetof(TetVertex3, value)}});
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    checkGl("MeshRenderer3 setup");
  }

  void takeValues(std::span<const double> v) {
    auto copy = std::make_shared<std::vector<double>>(v.begin(), v.end());
    copy->resize(mesh->tets.size(), std::numeric_limits<double>::quiet_NaN());
    range = finiteRange<double>(*copy);
    values = std::move(copy);
    dirty = true;
  }

  std::pair<double, double> displayRange(const Style3& style) const {
    return colorRange(style.autoRange, style.rangeLo, style.rangeHi, range);
  }

  void upload(const TetGeometry3& g) {
    glBindBuffer(GL_ARRAY_BUFFER, vbo.id());
    uploadDynamic<TetVertex3>(GL_ARRAY_BUFFER, g.vertices);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    origin = g.origin;
    vertexCount = g.vertices.size();
    shownTets = g.visibleTetCount;
    ++uploads;
  }

  // Brings the buffer up to date with the mesh, values and options: built
  // here, or asked of the builder and uploaded when it is done (the first
  // time it is waited for, so that something is shown).
  void syncGeometry(const TetGeometryOptions& options) {
    const bool stale = dirty || !(options == requested);
    requested = options;
    dirty = false;
    if (!builder) {
      if (stale)
        upload(buildTetGeometry(*mesh, *values, *neighbours, options, box));
      return;
    }
    if (stale)
      builder->request({mesh, neighbours, values, options, box});
    if (uploads == 0)
      builder->wait();
    if (std::optional<TetGeometry3> g = builder->take())
      upload(*g);
  }

  void drawMesh(const View3& view, const Style3& style, int width, int height) {
    syncGeometry(style.geometry);
    if (vertexCount == 0)
      return;
    const float s = std::max(style.uiScale, 0.25f);
    const auto [lo, hi] = displayRange(style);
    // In double, relative to the mesh's origin, then to float: positions far
    // from 0 keep their precision.
    const glm::mat4 modelView(view.viewMatrix() * glm::translate(glm::dmat4(1.0), origin));
    const glm::mat4 projection(view.projectionMatrix(width, height));
    glm::vec3 light = style.lightFromCamera;
    light = glm::length(light) > 0.0f ? glm::normalize(light) : glm::vec3(0.0f, 0.0f, 1.0f);

    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
    if (style.cullBackFaces) {
      glEnable(GL_CULL_FACE);
      glCullFace(GL_BACK);
      glFrontFace(GL_CCW);
    }
    fill.use();
    glUniformMatrix4fv(fill.uniform("uModelView"), 1, GL_FALSE, glm::value_ptr(modelView));
    glUniformMatrix4fv(fill.uniform("uProjection"), 1, GL_FALSE, glm::value_ptr(projection));
    glUniform1i(fill.uniform("uColorMap"), kColorMapUnit);
    glUniform1f(fill.uniform("uMapSize"), static_cast<float>(kColorMapSize));
    glUniform2f(fill.uniform("uRange"), static_cast<float>(lo), static_cast<float>(hi));
    setColorUniform(fill.uniform("uNoValueColor"), style.noValueColor);
    glUniform3f(fill.uniform("uLight"), light.x, light.y, light.z);
    glUniform1f(fill.uniform("uAmbient"), style.ambient);
    glUniform1f(fill.uniform("uDiffuse"), style.diffuse);
    glUniform1f(fill.uniform("uSpecular"), style.specular);
    glUniform1f(fill.uniform("uShininess"), std::max(style.shininess, 1.0f));
    setColorUniform(fill.uniform("uEdgeColor"), style.edgeColor);
    glUniform1f(fill.uniform("uEdgeWidth"), style.showEdges ? std::max(style.edgeWidth, 0.0f) * s : 0.0f);
    glUniform1f(fill.uniform("uEdgeFade"), std::max(style.edgeFadeLength, 0.0f) * s);
    glActiveTexture(GL_TEXTURE0 + kColorMapUnit);
    glBindTexture(GL_TEXTURE_1D, colorMap.id());
    glBindVertexArray(vao.id());
    glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(vertexCount));
    glBindVertexArray(0);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
  }

  void buildLegend(OverlayGeometry& ui, const Style3& style, int width, int height) const {
    const UiMetrics m = uiMetrics3(style);
    const LegendLayout L = legendLayout3(style, width, height);
    const auto [lo, hi] = displayRange(style);
    appendUpwardText(ui, style.quantityName, L.labelPos, m.textScale, style.textColor);

    const auto bh = static_cast<float>(L.bar.height);
    const Ticks ticks = niceTicks(lo, hi, std::clamp(static_cast<int>(bh / (6.0f * m.textHeight)), 2, 8));
    // The range's ends are labelled (one more decimal than the ticks, unless
    // a tick falls on them); nice ticks too close to an end make way.
    const double step = ticks.values.size() >= 2 ? ticks.values[1] - ticks.values[0] : hi - lo;
    BarLabels labels;
    for (double end : {lo, hi}) {
      const bool onTick = std::any_of(ticks.values.begin(), ticks.values.end(),
                                      [&](double v) { return std::abs(v - end) < 1e-9 * step; });
      labels.emplace_back(end, formatTick(end, ticks.decimals + (onTick ? 0 : 1)));
    }
    addTickLabels(labels, ticks, L, m, lo, hi, true);
    appendColorBar(ui, L, m, lo, hi, rangeOverflow(range, lo, hi), labels, style.textColor);
  }

  std::string defaultTitle() const {
    return defaultTitle3(mesh->points.size(), mesh->tets.size(), shownTets);
  }

  void draw(const View3& view, const Style3& style, int width, int height) {
    drawPicture(*this, view, style, hasMesh, uiMetrics3(style), width, height);
    checkGl("MeshRenderer3::draw");
  }
};

MeshRenderer3::MeshRenderer3() : impl_(std::make_unique<Impl>()) {}
MeshRenderer3::~MeshRenderer3() = default;

void MeshRenderer3::setMesh(const TetMesh& mesh, std::span<const double> values) {
  setMesh(std::make_shared<const TetMesh>(mesh), nullptr, values);
}

void MeshRenderer3::setMesh(std::shared_ptr<const TetMesh> mesh,
                            std::shared_ptr<const TetNeighbours> neighbours, std::span<const double> values) {
  if (!mesh)
    throw std::invalid_argument("MeshRenderer3::setMesh: no mesh");
  // Checked before anything is replaced.
  if (!neighbours) {
    neighbours = std::make_shared<const TetNeighbours>(tetNeighbours(*mesh));
  } else {
    checkTetIndices(*mesh);
    if (neighbours->size() != mesh->tets.size())
      throw std::invalid_argument("MeshRenderer3::setMesh: neighbours of " +
                                  std::to_string(neighbours->size()) + " tets for a mesh of " +
                                  std::to_string(mesh->tets.size()));
  }
  Impl& d = *impl_;
  d.mesh = std::move(mesh);
  d.neighbours = std::move(neighbours);
  d.box = Box3::of(d.mesh->points);
  d.takeValues(values);
  d.hasMesh = true;
}

void MeshRenderer3::setValues(std::span<const double> values) {
  impl_->takeValues(values);
}

void MeshRenderer3::setPositions(std::span<const glm::dvec3> points) {
  Impl& d = *impl_;
  if (points.size() != d.mesh->points.size())
    throw std::invalid_argument("MeshRenderer3::setPositions: " + std::to_string(points.size()) +
                                " points for a mesh of " + std::to_string(d.mesh->points.size()));
  // A new mesh, not a change to the old one: a build under way may read it.
  auto moved = std::make_shared<TetMesh>(*d.mesh);
  moved->points.assign(points.begin(), points.end());
  d.mesh = std::move(moved);
  d.box = Box3::of(d.mesh->points);
  d.dirty = true;
}

void MeshRenderer3::buildInBackground(bool on) {
  Impl& d = *impl_;
  if (on && !d.builder)
    d.builder = std::make_unique<TetGeometryBuilder3>();
  else if (!on)
    d.builder.reset();
  d.dirty = true; // what the old builder was building is not in the buffer
}

void MeshRenderer3::finishGeometry(const TetGeometryOptions& options) {
  Impl& d = *impl_;
  if (!d.hasMesh)
    return;
  if (d.builder) {
    d.syncGeometry(options);
    d.builder->wait();
    if (std::optional<TetGeometry3> g = d.builder->take())
      d.upload(*g);
  }
}

bool MeshRenderer3::geometryPending() const {
  return impl_->builder && impl_->builder->pending();
}

void MeshRenderer3::draw(const View3& view, const Style3& style, int width, int height) {
  impl_->draw(view, style, width, height);
}

Box3 MeshRenderer3::bounds() const {
  return impl_->box;
}
std::optional<std::pair<double, double>> MeshRenderer3::dataRange() const {
  return impl_->range;
}
std::pair<double, double> MeshRenderer3::displayRange(const Style3& style) const {
  return impl_->displayRange(style);
}
std::size_t MeshRenderer3::drawnTriangles() const {
  return impl_->vertexCount / 3;
}
std::size_t MeshRenderer3::visibleTets() const {
  return impl_->shownTets;
}
std::uint64_t MeshRenderer3::geometryUploads() const {
  return impl_->uploads;
}

} // namespace vdt::render
