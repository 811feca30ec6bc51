// Picking in the 3D view: the ray through a pixel goes through what
// View3::project puts there, and the tet a pixel picks is the one an
// independent clipping of the ray against every visible (shrunk) tet finds
// first, under the slice and the filter as drawn.
#include "render/view/pick3.h"

#include "core/points/scenes.h"
#include "core/tet/delaunay3.h"

#include <glm/geometric.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <random>

using namespace vdt;
using namespace vdt::render;

namespace {

constexpr int kW = 640, kH = 480;

TetMesh cubeMesh() {
  return delaunay3(makeScene({"cube", 300, 1})).mesh.toTetMesh();
}

glm::dvec3 centroid(const TetMesh& m, std::size_t t) {
  glm::dvec3 c(0.0);
  for (std::uint32_t v : m.tets[t])
    c += m.points[v];
  return c * 0.25;
}

// Reference: the interval of the ray inside tet t (shrunk by k) by clipping
// against its four face planes (Cyrus–Beck), no triangles involved. Returns
// the entry distance, or +inf when the ray misses the tet.
double entryByClipping(const TetMesh& m, std::size_t t, double k, const Ray3& ray) {
  std::array<glm::dvec3, 4> p;
  const glm::dvec3 c = centroid(m, t);
  for (std::size_t i = 0; i < 4; ++i)
    p[i] = c + k * (m.points[m.tets[t][i]] - c);
  double lo = 0.0, hi = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < 4; ++i) {
    const glm::dvec3& a = p[(i + 1) % 4];
    glm::dvec3 n = glm::cross(p[(i + 2) % 4] - a, p[(i + 3) % 4] - a);
    if (glm::dot(n, p[i] - a) < 0.0)
      n = -n; // inward, towards the vertex opposite the face
    const double s = glm::dot(n, ray.origin - a), d = glm::dot(n, ray.direction);
    if (d == 0.0) {
      if (s < 0.0)
        return std::numeric_limits<double>::infinity();
      continue;
    }
    const double at = -s / d;
    if (d > 0.0)
      lo = std::max(lo, at);
    else
      hi = std::min(hi, at);
  }
  return lo <= hi ? lo : std::numeric_limits<double>::infinity();
}

// The tet the reference sees first, and the gap to the runner-up's entry.
struct Reference {
  int tet = -1;
  double entry = std::numeric_limits<double>::infinity();
  double margin = std::numeric_limits<double>::infinity();
};
Reference firstByClipping(const TetMesh& m, std::span<const std::uint8_t> visible, double k,
                          const Ray3& ray) {
  Reference r;
  for (std::size_t t = 0; t < m.tets.size(); ++t) {
    if (!visible[t])
      continue;
    const double e = entryByClipping(m, t, k, ray);
    if (e < r.entry) {
      r.margin = r.entry - e;
      r.entry = e;
      r.tet = int(t);
    } else {
      r.margin = std::min(r.margin, e - r.entry);
    }
  }
  return r;
}

View3 fitted(const TetMesh& m, double yaw, double pitch) {
  View3 v;
  v.yawDeg = yaw;
  v.pitchDeg = pitch;
  v.fit(Box3::of(m.points), kW, kH, 20.0);
  return v;
}

glm::dvec2 pixelOf(const View3& v, const glm::dvec3& p) {
  const glm::dvec3 q = v.project(p, kW, kH);
  return {q.x, q.y};
}

TEST(Pick3, RayGoesThroughWhatProjectShowsThere) {
  View3 v;
  v.target = {0.3, -0.2, 0.5};
  v.distance = 3.0;
  v.yawDeg = 37.0;
  v.pitchDeg = -25.0;
  v.lensShift = {0.2, -0.1};
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-0.8, 0.8);
  for (int i = 0; i < 50; ++i) {
    const glm::dvec3 p = v.target + glm::dvec3(u(rng), u(rng), u(rng));
    const Ray3 ray = pixelRay(v, pixelOf(v, p), kW, kH);
    EXPECT_NEAR(glm::length(ray.direction), 1.0, 1e-12);
    const glm::dvec3 e = p - ray.origin;
    const double along = glm::dot(e, ray.direction);
    EXPECT_GT(along, 0.0);
    EXPECT_LT(glm::length(e - along * ray.direction), 1e-9) << "point " << i;
  }
  EXPECT_LT(glm::length(pixelRay(v, {0.0, 0.0}, kW, kH).origin - v.eye()), 1e-12);
}

TEST(Pick3, RayTriangleDistancesAndMisses) {
  const Ray3 ray{{0.25, 0.25, 5.0}, {0.0, 0.0, -1.0}};
  const glm::dvec3 a(0, 0, 1), b(1, 0, 1), c(0, 1, 1);
  ASSERT_TRUE(rayTriangle(ray, a, b, c));
  EXPECT_DOUBLE_EQ(*rayTriangle(ray, a, b, c), 4.0);
  EXPECT_DOUBLE_EQ(*rayTriangle(ray, a, c, b), 4.0) << "either side facing";
  EXPECT_FALSE(rayTriangle(Ray3{{0.8, 0.8, 5.0}, {0, 0, -1}}, a, b, c)) << "beside the triangle";
  EXPECT_FALSE(rayTriangle(Ray3{{0.25, 0.25, 0.0}, {0, 0, -1}}, a, b, c)) << "behind the origin";
  EXPECT_FALSE(rayTriangle(Ray3{{0.25, 0.25, 1.0}, {1, 0, 0}}, a, b, c)) << "in its plane";
}

TEST(Pick3, ALoneVisibleTetIsPickedAtItsCentroid) {
  const TetMesh m = cubeMesh();
  const View3 v = fitted(m, 30.0, 20.0);
  for (std::size_t t = 0; t < m.tets.size(); t += 37) {
    std::vector<std::uint8_t> visible(m.tets.size(), 0);
    visible[t] = 1;
    const Ray3 ray = pixelRay(v, pixelOf(v, centroid(m, t)), kW, kH);
    const TetHit hit = pickTet(m, visible, 0.9, ray);
    EXPECT_EQ(hit.tet, int(t));
    EXPECT_NEAR(hit.distance, entryByClipping(m, t, 0.9, ray), 1e-9);
  }
}

TEST(Pick3, AgreesWithClippingOverThePicture) {
  const TetMesh m = cubeMesh();
  const std::vector<std::uint8_t> all(m.tets.size(), 1);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> px(0.0, kW), py(0.0, kH);
  int hits = 0, checked = 0;
  for (double shrink : {0.6, 1.0}) {
    const View3 v = fitted(m, -50.0, 35.0);
    for (int i = 0; i < 150; ++i) {
      const Ray3 ray = pixelRay(v, {px(rng), py(rng)}, kW, kH);
      const Reference ref = firstByClipping(m, all, shrink, ray);
      if (ref.margin < 1e-9)
        continue; // two tets enter at the same point (a shared face): either is right
      ++checked;
      const TetHit hit = pickTet(m, all, shrink, ray);
      EXPECT_EQ(hit.tet, ref.tet) << "shrink " << shrink << " ray " << i;
      hits += hit.tet >= 0 ? 1 : 0;
    }
  }
  EXPECT_GT(checked, 250);
  EXPECT_GT(hits, 50) << "the rays meet the mesh";
  EXPECT_LT(hits, checked) << "and miss it";
}

// The first visible tet, by the reference, whose centroid no other visible
// tet hides: what a click on its middle must pick.
int unhiddenTet(const TetMesh& m, std::span<const std::uint8_t> visible, double k, const View3& v,
                const std::function<bool(const glm::dvec3&)>& want) {
  for (std::size_t t = 0; t < m.tets.size(); ++t) {
    if (!visible[t] || !want(centroid(m, t)))
      continue;
    const Reference ref = firstByClipping(m, visible, k, pixelRay(v, pixelOf(v, centroid(m, t)), kW, kH));
    if (ref.tet == int(t) && ref.margin > 1e-6)
      return int(t);
  }
  return -1;
}

TEST(Pick3, PixelPicksTheTetDrawnThereAndNothingOnTheBackground) {
  const TetMesh m = cubeMesh();
  const View3 v = fitted(m, 30.0, 20.0);
  TetGeometryOptions o;
  o.slice.enabled = false;
  const Box3 bounds = Box3::of(m.points);
  const std::vector<std::uint8_t> all(m.tets.size(), 1);
  const int t = unhiddenTet(m, all, o.shrink, v, [](const glm::dvec3&) { return true; });
  ASSERT_GE(t, 0);
  EXPECT_EQ(pickTetAtPixel(m, {}, o, bounds, v, pixelOf(v, centroid(m, std::size_t(t))), kW, kH), t);
  // The fitted mesh keeps 20 px from the edges: the corners are background.
  EXPECT_EQ(pickTetAtPixel(m, {}, o, bounds, v, {2.0, 2.0}, kW, kH), -1);
  EXPECT_EQ(pickTetAtPixel(m, {}, o, bounds, v, {kW - 2.0, kH - 2.0}, kW, kH), -1);
}

TEST(Pick3, ATetCutAwayByTheSliceCannotBePicked) {
  const TetMesh m = cubeMesh();
  // Looking along -x: the eye is on the side the slice cuts away.
  const View3 v = fitted(m, 0.0, 10.0);
  const Box3 bounds = Box3::of(m.points);
  TetGeometryOptions o;
  o.slice.enabled = true;
  o.slice.normal = {1.0, 0.0, 0.0};
  o.slice.position = 0.5;
  const double offset = sliceOffset(o.slice, bounds);
  const std::vector<std::uint8_t> all(m.tets.size(), 1);
  // A tet in front (x beyond the plane's offset) that a click finds with
  // the slice off.
  const int t = unhiddenTet(m, all, o.shrink, v, [&](const glm::dvec3& c) { return c.x > offset + 0.05; });
  ASSERT_GE(t, 0);
  const glm::dvec2 at = pixelOf(v, centroid(m, std::size_t(t)));
  TetGeometryOptions off = o;
  off.slice.enabled = false;
  ASSERT_EQ(pickTetAtPixel(m, {}, off, bounds, v, at, kW, kH), t);

  const std::vector<std::uint8_t> kept = visibleTets(m, {}, o, bounds);
  ASSERT_FALSE(kept[std::size_t(t)]);
  const int behind = pickTetAtPixel(m, {}, o, bounds, v, at, kW, kH);
  EXPECT_NE(behind, t);
  if (behind >= 0) {
    EXPECT_TRUE(kept[std::size_t(behind)]) << "only what the slice keeps";
  }
  EXPECT_EQ(behind, firstByClipping(m, kept, o.shrink, pixelRay(v, at, kW, kH)).tet);
}

TEST(Pick3, TheNearerOfTwoTetsWins) {
  // Two small regular-ish tets on the x axis, one at x = -1, one at x = +1.
  TetMesh m;
  const std::array<glm::dvec3, 4> shape{glm::dvec3(0.2, 0.2, 0.2), glm::dvec3(0.2, -0.2, -0.2),
                                        glm::dvec3(-0.2, 0.2, -0.2), glm::dvec3(-0.2, -0.2, 0.2)};
  for (double x : {-1.0, 1.0})
    for (const glm::dvec3& p : shape)
      m.points.push_back(p + glm::dvec3(x, 0.0, 0.0));
  m.tets = {{0, 1, 2, 3}, {4, 5, 6, 7}};
  TetGeometryOptions o;
  o.slice.enabled = false;
  const Box3 bounds = Box3::of(m.points);
  for (double yaw : {0.0, 180.0}) {
    View3 v;
    v.yawDeg = yaw; // 0: the eye on +x, 180: on -x
    v.pitchDeg = 0.0;
    v.distance = 6.0;
    const glm::dvec2 centre(kW / 2.0 + 3.0, kH / 2.0 + 2.0); // off the edges that cross the axis
    const int nearer = yaw == 0.0 ? 1 : 0;
    EXPECT_EQ(pickTetAtPixel(m, {}, o, bounds, v, centre, kW, kH), nearer) << "yaw " << yaw;
    // Hidden by the filter, the nearer one lets the click through.
    std::vector<std::uint8_t> onlyFar(2, 0);
    onlyFar[std::size_t(1 - nearer)] = 1;
    EXPECT_EQ(pickTet(m, onlyFar, 0.9, pixelRay(v, centre, kW, kH)).tet, 1 - nearer);
  }
}

} // namespace
