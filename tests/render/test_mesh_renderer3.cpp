// The tetrahedral mesh renderer: which faces are built (no GL), and pixels of
// offscreen renders (OSMesa, no display).
#include "core/base/errors.h"
#include "core/tet/quality3.h"
#include "core/tet/tet_numbering.h"
#include "render/draw/mesh_renderer3.h"
#include "render/draw/picture3.h"
#include "render/draw/screen_text.h"
#include "render/gl/offscreen_context.h"
#include "render/view/color_map.h"
#include "render/view/tet_geometry3.h"
#include "render_test_util.h"

// stbi_load comes from libstb, as in test_png.cpp (one definition per test
// executable).
#include <stb/stb_image.h>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <random>
#include <vector>

#include <unistd.h>

using namespace vdt;
using namespace vdt::render;
using namespace vdt::render::testing;

namespace {

constexpr int W = 240, H = 180;

// The regular tet with edge 2*sqrt(2) around the origin.
TetMesh regularTet(glm::dvec3 offset = glm::dvec3(0.0)) {
  TetMesh m;
  m.points = {offset + glm::dvec3(1, 1, 1), offset + glm::dvec3(1, -1, -1), offset + glm::dvec3(-1, 1, -1),
              offset + glm::dvec3(-1, -1, 1)};
  m.tets = {{0, 1, 2, 3}};
  return m;
}

// Unlit colours (ambient 1), no edges, no legend or title: pixels show the
// colour map directly.
Style3 flatStyle() {
  Style3 s;
  s.ambient = 1.0f;
  s.diffuse = 0.0f;
  s.specular = 0.0f;
  s.showEdges = false;
  s.showLegend = false;
  s.showTitle = false;
  s.geometry.shrink = 1.0;
  s.geometry.slice.enabled = false;
  s.background = {0.2f, 0.4f, 0.6f, 1.0f};
  return s;
}

// One draw of the mesh with the given view into OSMesa's own buffer (one
// sample per pixel: sharp edges to test against).
Image draw(const TetMesh& mesh, const std::vector<double>& values, const Style3& style, const View3& view) {
  OffscreenContext context(W, H);
  Image image;
  {
    MeshRenderer3 renderer;
    renderer.setMesh(mesh, values);
    renderer.draw(view, style, W, H);
    image = readPixels(W, H);
  }
  return image;
}

View3 fitted(const Box3& box, double yaw = 30.0, double pitch = 20.0) {
  View3 v;
  v.yawDeg = yaw;
  v.pitchDeg = pitch;
  v.fit(box, W, H, 10.0);
  return v;
}

bool isBackground(const Image& image, int x, int y, const Style3& style) {
  return maxDifference(rgb(image.pixel(x, y)), rgb(style.background)) <= 2;
}

int coveredPixels(const Image& image, const Style3& style) {
  int n = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      n += isBackground(image, x, y, style) ? 0 : 1;
  return n;
}

// Signed distance of q to the convex hull of the points (negative inside).
double hullDistance(std::vector<glm::dvec2> p, glm::dvec2 q) {
  std::sort(p.begin(), p.end(), [](auto a, auto b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  auto cross = [](glm::dvec2 o, glm::dvec2 a, glm::dvec2 b) {
    return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
  };
  std::vector<glm::dvec2> hull(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) { // Andrew's monotone chain
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], p[i]) <= 0)
      --k;
    hull[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && cross(hull[k - 2], hull[k - 1], p[i]) <= 0)
      --k;
    hull[k++] = p[i];
  }
  hull.resize(k - 1); // counter-clockwise in a y-up frame
  double inside = -1e300, outside = 1e300;
  bool out = false;
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const glm::dvec2 a = hull[i], b = hull[(i + 1) % hull.size()];
    const glm::dvec2 e = b - a;
    const double side = -cross(a, b, q) / glm::length(e); // > 0: outside this edge
    inside = std::max(inside, side);
    const double t = std::clamp(glm::dot(q - a, e) / glm::dot(e, e), 0.0, 1.0);
    outside = std::min(outside, glm::length(q - (a + t * e)));
    out = out || side > 0.0;
  }
  return out ? outside : inside;
}

std::array<int, 3> mapColor(double v, double lo, double hi) {
  return rgb(ColorMap::viridis().color8(static_cast<float>((v - lo) / (hi - lo))));
}

glm::dvec2 pixelOf(const View3& v, const glm::dvec3& p) {
  return glm::dvec2(v.project(p, W, H));
}

} // namespace

// --- Faces (CPU) ---------------------------------------------------------

TEST(TetGeometry3, NeighboursOfALatticeAndItsBoundary) {
  const int n = 3;
  const TetMesh m = cubeLattice(n);
  const TetNeighbours nb = tetNeighbours(m);
  ASSERT_EQ(nb.size(), m.tets.size());
  std::size_t boundary = 0;
  for (std::size_t t = 0; t < nb.size(); ++t)
    for (int f = 0; f < 4; ++f) {
      const std::int32_t o = nb[t][static_cast<std::size_t>(f)];
      if (o < 0) {
        ++boundary;
        continue;
      }
      // Symmetric: the neighbour names this tet back across one of its faces.
      const auto& back = nb[static_cast<std::size_t>(o)];
      EXPECT_EQ(std::count(back.begin(), back.end(), static_cast<std::int32_t>(t)), 1);
    }
  EXPECT_EQ(boundary, static_cast<std::size_t>(12 * n * n)); // 6 sides, n^2 squares, 2 triangles each
}

TEST(TetGeometry3, UnshrunkWithNothingHiddenOnlyTheBoundaryIsBuilt) {
  const TetMesh m = cubeLattice(3);
  const std::vector<double> values(m.tets.size(), 45.0);
  TetGeometryOptions o;
  o.shrink = 1.0;
  o.slice.enabled = false;
  const Box3 box = Box3::of(m.points);
  const TetGeometry3 g = buildTetGeometry(m, values, tetNeighbours(m), o, box);
  EXPECT_EQ(g.triangleCount(), 12u * 9u);
  EXPECT_EQ(g.visibleTetCount, m.tets.size());
  // Every boundary vertex lies on the cube's surface (relative to the origin).
  for (const TetVertex3& v : g.vertices) {
    const glm::dvec3 p = glm::dvec3(v.position[0], v.position[1], v.position[2]) + g.origin;
    const double toSurface = std::min({p.x, p.y, p.z, 1.0 - p.x, 1.0 - p.y, 1.0 - p.z});
    EXPECT_NEAR(toSurface, 0.0, 1e-6);
  }
}

TEST(TetGeometry3, SliceKeepsOneSideAndShowsTheCut) {
  const TetMesh m = cubeLattice(2); // cube faces at x = 0, 0.5, 1
  const std::vector<double> values(m.tets.size(), 45.0);
  const Box3 box = Box3::of(m.points);
  TetGeometryOptions o;
  o.shrink = 1.0; // slice through the middle of x (the default)
  const auto nb = tetNeighbours(m);
  const TetGeometry3 g = buildTetGeometry(m, values, nb, o, box);
  EXPECT_EQ(g.visibleTetCount, m.tets.size() / 2);
  // The kept half [0, 0.5] x [0, 1]^2 is 1 x 2 x 2 cubes: 16 squares of surface.
  EXPECT_EQ(g.triangleCount(), 32u);
  for (const TetVertex3& v : g.vertices)
    EXPECT_LE(v.position[0] + g.origin.x, 0.5 + 1e-6);
  // The other side.
  o.slice.normal = {-1.0, 0.0, 0.0};
  const TetGeometry3 other = buildTetGeometry(m, values, nb, o, box);
  EXPECT_EQ(other.visibleTetCount, m.tets.size() / 2);
  for (const TetVertex3& v : other.vertices)
    EXPECT_GE(v.position[0] + other.origin.x, 0.5 - 1e-6);
  // Position 1 keeps everything, 0 nothing.
  o.slice.position = 1.0;
  EXPECT_EQ(buildTetGeometry(m, values, nb, o, box).visibleTetCount, m.tets.size());
  o.slice.position = 0.0;
  EXPECT_EQ(buildTetGeometry(m, values, nb, o, box).visibleTetCount, 0u);
  // Shrunk, every face of every kept tet is built.
  o = TetGeometryOptions{};
  EXPECT_EQ(buildTetGeometry(m, values, nb, o, box).triangleCount(), 4 * m.tets.size() / 2);
}

TEST(TetGeometry3, FilterShowsOnlyWorseTets) {
  const TetMesh m = cubeLattice(2);
  std::vector<double> values(m.tets.size());
  for (std::size_t t = 0; t < values.size(); ++t)
    values[t] = static_cast<double>(t); // 0 .. 47
  values[40] = std::numeric_limits<double>::quiet_NaN();
  TetGeometryOptions o;
  o.slice.enabled = false;
  o.filter.enabled = true;
  o.filter.threshold = 10.0;
  const Box3 box = Box3::of(m.points);
  std::vector<std::uint8_t> visible = visibleTets(m, values, o, box);
  for (std::size_t t = 0; t < values.size(); ++t)
    EXPECT_EQ(visible[t], t < 10 || t == 40 ? 1 : 0) << t; // NaN counts as worse
  o.filter.showBelow = false;                              // worse = larger
  visible = visibleTets(m, values, o, box);
  for (std::size_t t = 0; t < values.size(); ++t)
    EXPECT_EQ(visible[t], t > 10 ? 1 : 0) << t;
  // Missing values are NaN too.
  o.filter.showBelow = true;
  visible = visibleTets(m, std::span<const double>(values.data(), 5), o, box);
  EXPECT_EQ(std::count(visible.begin(), visible.end(), 1), static_cast<long>(m.tets.size()));
}

TEST(TetGeometry3, NormalsPointOutOfEachTetAndShrinkMovesTowardsTheCentroid) {
  TetMesh m = regularTet();
  std::swap(m.tets[0][0], m.tets[0][1]); // the other orientation: normals must not care
  const glm::dvec3 c(0.0);
  for (double shrink : {1.0, 0.5}) {
    TetGeometryOptions o;
    o.slice.enabled = false;
    o.shrink = shrink;
    const TetGeometry3 g = buildTetGeometry(m, {}, tetNeighbours(m), o, Box3::of(m.points));
    ASSERT_EQ(g.triangleCount(), 4u);
    for (std::size_t i = 0; i < g.vertices.size(); i += 3) {
      glm::dvec3 mid(0.0);
      for (std::size_t k = 0; k < 3; ++k) {
        const auto& v = g.vertices[i + k];
        const glm::dvec3 p = glm::dvec3(v.position[0], v.position[1], v.position[2]) + g.origin;
        mid += p / 3.0;
        EXPECT_NEAR(glm::length(p - c), shrink * std::sqrt(3.0), 1e-6); // vertices at radius sqrt(3)
        EXPECT_EQ(v.value, kNoValue);                                   // no values given
      }
      const auto& v = g.vertices[i];
      const glm::dvec3 n(v.normal[0], v.normal[1], v.normal[2]);
      EXPECT_NEAR(glm::length(n), 1.0, 1e-6);
      auto at = [&](std::size_t k) {
        const auto& q = g.vertices[i + k].position;
        return glm::dvec3(q[0], q[1], q[2]);
      };
      EXPECT_GT(glm::dot(glm::cross(at(1) - at(0), at(2) - at(0)), n), 0.0); // counter-clockwise from outside
      EXPECT_NEAR(glm::dot(n, glm::normalize(mid - c)), 1.0, 1e-6); // regular: normal through the centroid
    }
  }
}

TEST(TetGeometry3, BadIndicesAreRejected) {
  TetMesh m = regularTet();
  m.tets.push_back({0, 1, 2, 7});
  EXPECT_THROW(tetNeighbours(m), std::invalid_argument);
}

// --- Pixels ----------------------------------------------------------------

TEST(MeshRenderer3, ARegularTetCoversItsProjectedOutlineOnly) {
  const TetMesh m = regularTet();
  const Style3 style = flatStyle();
  const View3 view = fitted(Box3::of(m.points));
  const Image image = draw(m, {40.0}, style, view);
  std::vector<glm::dvec2> corners;
  for (const auto& p : m.points)
    corners.push_back(pixelOf(view, p));
  int inside = 0, outside = 0;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const double d = hullDistance(corners, {x + 0.5, y + 0.5});
      const bool bg = isBackground(image, x, y, style);
      if (d < -1.0) {
        ++inside;
        EXPECT_FALSE(bg) << "pixel " << x << ", " << y << " inside the outline";
      } else if (d > 1.0) {
        ++outside;
        EXPECT_TRUE(bg) << "pixel " << x << ", " << y << " outside the outline";
      }
    }
  EXPECT_GT(inside, W * H / 8); // the fit makes it large
  EXPECT_GT(outside, W * H / 8);
}

TEST(MeshRenderer3, ColourFollowsTheValueThroughTheColourMap) {
  const TetMesh m = regularTet();
  Style3 style = flatStyle();
  const View3 view = fitted(Box3::of(m.points));
  const glm::dvec2 centre = pixelOf(view, glm::dvec3(0.0));
  std::array<int, 3> previous{-1000, 0, 0};
  for (double v : {5.0, 35.0, 65.0}) {
    const auto c = pixelAt(draw(m, {v}, style, view), centre);
    EXPECT_LE(maxDifference(c, mapColor(v, 0.0, kRegularTetDihedralDeg)), 3) << v << " " << show(c);
    EXPECT_GT(maxDifference(c, previous), 40);
    previous = c;
  }
  // Other ranges; values outside take the end colours; no value is grey.
  style.rangeLo = 30.0;
  style.rangeHi = 40.0;
  EXPECT_LE(maxDifference(pixelAt(draw(m, {32.5}, style, view), centre), mapColor(0.25, 0, 1)), 3);
  EXPECT_LE(maxDifference(pixelAt(draw(m, {90.0}, style, view), centre), mapColor(1, 0, 1)), 3);
  EXPECT_LE(maxDifference(pixelAt(draw(m, {std::nan("")}, style, view), centre), rgb(style.noValueColor)), 3);
  EXPECT_LE(maxDifference(pixelAt(draw(m, {}, style, view), centre), rgb(style.noValueColor)), 3);
}

TEST(MeshRenderer3, LightingTellsFacesApart) {
  const TetMesh m = cubeLattice(2);
  Style3 style = flatStyle();
  style.ambient = 0.3f;
  style.diffuse = 0.7f; // the default lighting
  const View3 view = fitted(Box3::of(m.points));
  const Image image = draw(m, std::vector<double>(m.tets.size(), 45.0), style, view);
  // Centres of three sides the camera sees (yaw 30, pitch 20: +x, +y, top).
  const double front = luminance(pixelAt(image, pixelOf(view, {1.0, 0.5, 0.5})));
  const double side = luminance(pixelAt(image, pixelOf(view, {0.5, 1.0, 0.5})));
  const double top = luminance(pixelAt(image, pixelOf(view, {0.5, 0.5, 1.0})));
  const double flat = luminance(mapColor(45.0, 0.0, kRegularTetDihedralDeg));
  for (double l : {front, side, top})
    EXPECT_LT(l, 1.2 * flat);
  EXPECT_GT(std::max({front, side, top}) - std::min({front, side, top}), 0.15 * flat);
  // The same plane, the same shade: the square of the +x side is one colour.
  const double front2 = luminance(pixelAt(image, pixelOf(view, {1.0, 0.2, 0.3})));
  EXPECT_NEAR(front, front2, 0.02 * flat);
}

TEST(MeshRenderer3, SliceHidesTheTetOnTheCutSide) {
  TetMesh m = regularTet({-3, 0, 0});
  const TetMesh right = regularTet({3, 0, 0});
  m.points.insert(m.points.end(), right.points.begin(), right.points.end());
  m.tets.push_back({4, 5, 6, 7});
  Style3 style = flatStyle();
  const View3 view = fitted(Box3::of(m.points), 90.0, 10.0); // looking along -y: x to the left
  const glm::dvec2 left = pixelOf(view, {-3, 0, 0}), rightPx = pixelOf(view, {3, 0, 0});
  const std::vector<double> values{10.0, 60.0};

  Image image = draw(m, values, style, view);
  EXPECT_FALSE(isBackground(image, int(left.x), int(left.y), style));
  EXPECT_FALSE(isBackground(image, int(rightPx.x), int(rightPx.y), style));

  style.geometry.slice.enabled = true; // normal +x through the middle: x > 0 goes
  image = draw(m, values, style, view);
  EXPECT_FALSE(isBackground(image, int(left.x), int(left.y), style));
  EXPECT_LE(maxDifference(pixelAt(image, left), mapColor(10.0, 0.0, kRegularTetDihedralDeg)), 3);
  EXPECT_TRUE(isBackground(image, int(rightPx.x), int(rightPx.y), style));

  style.geometry.slice.normal = {-1.0, 0.0, 0.0};
  image = draw(m, values, style, view);
  EXPECT_TRUE(isBackground(image, int(left.x), int(left.y), style));
  EXPECT_LE(maxDifference(pixelAt(image, rightPx), mapColor(60.0, 0.0, kRegularTetDihedralDeg)), 3);
}

TEST(MeshRenderer3, ShrinkReducesTheCoveredArea) {
  const TetMesh m = regularTet();
  Style3 style = flatStyle();
  const View3 view = fitted(Box3::of(m.points));
  const int full = coveredPixels(draw(m, {40.0}, style, view), style);
  style.geometry.shrink = 0.5;
  const int half = coveredPixels(draw(m, {40.0}, style, view), style);
  ASSERT_GT(full, 1000);
  // Area goes as the square of the size (perspective bends it a little).
  EXPECT_NEAR(static_cast<double>(half) / full, 0.25, 0.05);
}

TEST(MeshRenderer3, WireframeDrawsTheEdgesOfVisibleFaces) {
  const TetMesh m = regularTet();
  Style3 style = flatStyle();
  style.showEdges = true;
  style.edgeWidth = 4.0f;
  style.edgeColor = {0.9f, 0.1f, 0.1f, 1.0f}; // unlike viridis
  const View3 view = fitted(Box3::of(m.points));
  const Image image = draw(m, {40.0}, style, view);
  // Faces turned to the eye; points just inside their edges, and their centres.
  int checked = 0;
  for (const auto& f : kFaceVertexReversed) {
    const glm::dvec3 a = m.points[f[0]], b = m.points[f[1]], c = m.points[f[2]];
    const glm::dvec3 centre = (a + b + c) / 3.0;
    if (glm::dot(centre, view.eye() - centre) <= 0.0) // outward normal = centre direction
      continue;
    const glm::dvec2 pc = pixelOf(view, centre);
    EXPECT_LE(maxDifference(pixelAt(image, pc), mapColor(40.0, 0.0, kRegularTetDihedralDeg)), 3);
    for (const auto& [p, q] : {std::pair{a, b}, std::pair{b, c}, std::pair{c, a}}) {
      const glm::dvec2 mid = pixelOf(view, 0.5 * (p + q));
      const glm::dvec2 in = mid + glm::normalize(pc - mid) * 0.6; // within the line's 2 px half
      EXPECT_LE(maxDifference(pixelAt(image, in), rgb(style.edgeColor)), 40) << show(pixelAt(image, in));
      ++checked;
    }
  }
  EXPECT_GE(checked, 3);
  style.showEdges = false;
  EXPECT_EQ(coveredPixels(draw(m, {40.0}, style, view), style), coveredPixels(image, style));
}

TEST(MeshRenderer3, CullingBackFacesChangesNothingOnAClosedMesh) {
  const TetMesh m = cubeLattice(3);
  std::vector<double> values(m.tets.size());
  for (std::size_t t = 0; t < values.size(); ++t)
    values[t] = static_cast<double>(t % 70);
  Style3 style; // slice and shrink: the faces of many separate solids
  style.showLegend = false;
  style.showTitle = false;
  for (double shrink : {0.8, 1.0}) {
    style.geometry.shrink = shrink;
    const View3 view = fitted(Box3::of(m.points), -40.0, 35.0);
    style.cullBackFaces = true;
    const Image culled = draw(m, values, style, view);
    style.cullBackFaces = false;
    const Image both = draw(m, values, style, view);
    int different = 0;
    for (std::size_t i = 0; i < culled.rgba.size(); ++i)
      different += culled.rgba[i] != both.rgba[i] ? 1 : 0;
    // Wrong winding would remove whole faces; a few pixels on silhouettes,
    // where a back face ties a front one in depth, may go either way.
    EXPECT_LT(different, 30) << "shrink " << shrink;
    EXPECT_GT(coveredPixels(culled, style), W * H / 10);
  }
}

TEST(MeshRenderer3, GeometryIsRebuiltOnlyWhenWhatIsShownChanges) {
  OffscreenContext context(64, 64);
  const TetMesh m = cubeLattice(2);
  MeshRenderer3 r;
  r.setMesh(m, std::vector<double>(m.tets.size(), 45.0));
  Style3 style;
  const View3 view = fitted(r.bounds());
  r.draw(view, style, 64, 64);
  r.draw(view, style, 64, 64);
  EXPECT_EQ(r.geometryUploads(), 1u);
  style.edgeColor = {1, 0, 0, 1};
  style.rangeHi = 50.0;
  style.ambient = 0.5f;
  r.draw(view, style, 64, 64);
  EXPECT_EQ(r.geometryUploads(), 1u);
  style.geometry.slice.position = 0.3;
  r.draw(view, style, 64, 64);
  EXPECT_EQ(r.geometryUploads(), 2u);
  r.setValues(std::vector<double>(m.tets.size(), 30.0));
  r.draw(view, style, 64, 64);
  EXPECT_EQ(r.geometryUploads(), 3u);
  const auto expected = visibleTets(m, {}, style.geometry, r.bounds());
  EXPECT_EQ(r.visibleTets(), static_cast<std::size_t>(std::count(expected.begin(), expected.end(), 1)));
  EXPECT_LT(r.visibleTets(), m.tets.size() / 2); // x <= 0.3 cuts into the first layer of cubes
  ASSERT_TRUE(r.dataRange());
  EXPECT_EQ(r.dataRange()->first, 30.0);
  style.autoRange = true;
  const auto shown = r.displayRange(style); // one value: a small range around it
  EXPECT_LT(shown.first, 30.0);
  EXPECT_GT(shown.second, 30.0);
  std::vector<glm::dvec3> moved = m.points;
  for (auto& p : moved)
    p *= 2.0;
  r.setPositions(moved);
  EXPECT_EQ(r.bounds().hi, glm::dvec3(2.0));
  EXPECT_THROW(r.setPositions(std::vector<glm::dvec3>(3)), std::invalid_argument);
  TetMesh bad = m;
  bad.tets[0][0] = 999;
  EXPECT_THROW(r.setMesh(bad, {}), std::invalid_argument);
  EXPECT_EQ(r.bounds().hi, glm::dvec3(2.0)); // the previous mesh stays
}

// --- Pictures ----------------------------------------------------------------

TEST(Picture3, ColourBarFollowsTheColourMap) {
  const TetMesh m = cubeLattice(2);
  Picture3Options o;
  o.width = 480;
  o.height = 360;
  o.style.textColor = {0.8f, 0.0f, 0.6f, 1.0f};
  const Image image = renderPicture3(m, std::vector<double>(m.tets.size(), 45.0), "quality", o);
  o.style.quantityName = "quality";
  const LegendLayout L = legendLayout3(o.style, o.width, o.height);
  ASSERT_GT(L.bar.height, 50.0);
  const int x = static_cast<int>(L.bar.x + L.bar.width / 2);
  double previous = -1.0;
  for (int k = 0; k < 16; ++k) { // bottom to top
    const int y = static_cast<int>(L.bar.y + L.bar.height * (1.0 - (k + 0.5) / 16));
    const auto c = rgb(image.pixel(x, y));
    const float t = static_cast<float>((L.bar.y + L.bar.height - (y + 0.5)) / L.bar.height);
    EXPECT_LE(maxDifference(c, rgb(ColorMap::viridis().color8(t))), 4) << "t = " << t << " " << show(c);
    EXPECT_GT(luminance(c), previous);
    previous = luminance(c);
  }
  // The name, reading upwards right of the tick labels, in the text colour.
  const UiMetrics um = uiMetrics3(o.style);
  const float nameHeight = textWidth("quality", um.textScale);
  int ink = 0;
  for (int yy = static_cast<int>(L.labelPos.y); yy < static_cast<int>(L.labelPos.y + nameHeight); ++yy)
    for (int xx = static_cast<int>(L.labelPos.x); xx < static_cast<int>(L.labelPos.x + um.textHeight); ++xx)
      ink += maxDifference(rgb(image.pixel(xx, yy)), rgb(o.style.textColor)) <= 10 ? 1 : 0;
  EXPECT_GT(ink, 20);
  // Tick labels right of the ticks: "0" at the bottom of the bar.
  int tickInk = 0;
  for (int yy = static_cast<int>(L.bar.y + L.bar.height - um.textHeight);
       yy < static_cast<int>(L.bar.y + L.bar.height + um.textHeight); ++yy)
    for (int xx = static_cast<int>(L.labelX); xx < static_cast<int>(L.labelPos.x); ++xx)
      tickInk += maxDifference(rgb(image.pixel(xx, yy)), rgb(o.style.textColor)) <= 10 ? 1 : 0;
  EXPECT_GT(tickInk, 10);
  // Neither overlaps the other nor leaves the picture.
  EXPECT_GE(L.labelPos.x, L.labelX + textWidth("70.5", um.textScale));
  EXPECT_LE(L.labelPos.x + um.textHeight, o.width);
}

TEST(Picture3, WritesAPngOfTheRequestedSize) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("vdt_test_tetmesh_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "mesh.png").string();
  const TetMesh m = cubeLattice(3);
  std::vector<double> values(m.tets.size());
  std::mt19937 rng(3);
  for (double& v : values)
    v = std::uniform_real_distribution<double>(0.0, 70.0)(rng);
  Picture3Options o;
  o.width = 321;
  o.height = 203;
  writePicture3(m, values, "min dihedral angle (deg)", o, path);
  int w = 0, h = 0, n = 0;
  unsigned char* data = stbi_load(path.c_str(), &w, &h, &n, 4);
  ASSERT_NE(data, nullptr) << stbi_failure_reason();
  EXPECT_EQ(w, 321);
  EXPECT_EQ(h, 203);
  // Mostly background (white) with a mesh in it: many pixels of other colours.
  int coloured = 0;
  for (int i = 0; i < w * h; ++i)
    coloured += (data[4 * i] < 200 || data[4 * i + 1] < 200 || data[4 * i + 2] < 200) ? 1 : 0;
  stbi_image_free(data);
  EXPECT_GT(coloured, w * h / 10);
  EXPECT_LT(coloured, w * h * 9 / 10);
  EXPECT_THROW(writePicture3(m, values, "", o, (dir / "missing" / "mesh.png").string()), InputError);
  std::filesystem::remove_all(dir);
}
