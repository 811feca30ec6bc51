// Triangles built beside the drawing thread: the background builder gives
// exactly what buildTetGeometry gives, the newest request wins, errors come
// back to the caller, and a renderer building in the background draws the
// same pictures as one building at draw. Also: the neighbours a TetComplex
// hands over are those face matching finds.
#include "core/points/scenes.h"
#include "core/tet/delaunay3.h"
#include "render/draw/mesh_renderer3.h"
#include "render/draw/tet_geometry_builder3.h"
#include "render/gl/offscreen_context.h"
#include "render_test_util.h"

#include <gtest/gtest.h>

#include <cstring>
#include <memory>
#include <stdexcept>
#include <vector>

using namespace vdt;
using namespace vdt::render;
using namespace vdt::render::testing;

namespace {

bool sameGeometry(const TetGeometry3& a, const TetGeometry3& b) {
  return a.origin == b.origin && a.visibleTetCount == b.visibleTetCount &&
         a.vertices.size() == b.vertices.size() &&
         (a.vertices.empty() ||
          std::memcmp(a.vertices.data(), b.vertices.data(), a.vertices.size() * sizeof(TetVertex3)) == 0);
}

struct Scene {
  std::shared_ptr<const TetMesh> mesh;
  std::shared_ptr<const TetNeighbours> neighbours;
  std::shared_ptr<const std::vector<double>> values;
  Box3 bounds;

  TetGeometryInput input(const TetGeometryOptions& options) const {
    return {mesh, neighbours, values, options, bounds};
  }
  TetGeometry3 direct(const TetGeometryOptions& options) const {
    return buildTetGeometry(*mesh, *values, *neighbours, options, bounds);
  }
};

Scene latticeScene(int n) {
  Scene s;
  auto m = std::make_shared<TetMesh>(cubeLattice(n));
  auto v = std::make_shared<std::vector<double>>();
  for (std::size_t t = 0; t < m->tets.size(); ++t)
    v->push_back(double(t % 70));
  s.neighbours = std::make_shared<const TetNeighbours>(tetNeighbours(*m));
  s.bounds = Box3::of(m->points);
  s.mesh = std::move(m);
  s.values = std::move(v);
  return s;
}

TetGeometryOptions sliced(double position, double shrink) {
  TetGeometryOptions o;
  o.slice.position = position;
  o.shrink = shrink;
  return o;
}

TEST(TetComplexNeighbours, AreThoseThatFaceMatchingFinds) {
  const TetComplex complex = delaunay3(makeScene({"cube", 500, 2})).mesh;
  EXPECT_EQ(complex.finiteNeighbours(), tetNeighbours(complex.toTetMesh()));
}

TEST(TetGeometryBuilder3, GivesWhatABuildAtTheCallGives) {
  const Scene s = latticeScene(6);
  TetGeometryBuilder3 builder;
  EXPECT_FALSE(builder.take());
  for (const TetGeometryOptions& o : {sliced(0.5, 0.9), sliced(0.3, 1.0)}) {
    builder.request(s.input(o));
    builder.wait();
    EXPECT_TRUE(builder.pending()); // built, not taken yet
    const std::optional<TetGeometry3> g = builder.take();
    ASSERT_TRUE(g);
    EXPECT_FALSE(builder.pending());
    EXPECT_TRUE(sameGeometry(*g, s.direct(o)));
    EXPECT_GT(g->triangleCount(), 0u);
    EXPECT_FALSE(builder.take()); // taken once
  }
}

TEST(TetGeometryBuilder3, TheNewestRequestWins) {
  const Scene s = latticeScene(8);
  TetGeometryBuilder3 builder;
  for (int k = 1; k <= 9; ++k)
    builder.request(s.input(sliced(0.1 * k, 0.9)));
  builder.wait();
  const std::optional<TetGeometry3> g = builder.take();
  ASSERT_TRUE(g);
  EXPECT_TRUE(sameGeometry(*g, s.direct(sliced(0.9, 0.9))));
  EXPECT_FALSE(builder.take());
}

TEST(TetGeometryBuilder3, AFailedBuildThrowsAtTakeAndTheBuilderGoesOn) {
  const Scene s = latticeScene(2);
  Scene broken = s;
  broken.neighbours = std::make_shared<const TetNeighbours>(3); // not one per tet
  TetGeometryBuilder3 builder;
  builder.request(broken.input({}));
  builder.wait();
  EXPECT_THROW(builder.take(), std::invalid_argument);
  builder.request(s.input({}));
  builder.wait();
  const std::optional<TetGeometry3> g = builder.take();
  ASSERT_TRUE(g);
  EXPECT_TRUE(sameGeometry(*g, s.direct({})));
}

TEST(TetGeometryBuilder3, IsDestroyedWhileBuilding) {
  const Scene s = latticeScene(12); // 10^4 tets: still building when the destructor runs
  for (int k = 0; k < 5; ++k) {
    TetGeometryBuilder3 builder;
    builder.request(s.input(sliced(0.5, 0.9)));
    builder.request(s.input(sliced(0.7, 0.9)));
  }
  SUCCEED(); // joined without hanging; ASan and TSan runs check the rest
}

// --- The renderer in the background mode --------------------------------------

constexpr int kW = 160, kH = 120;

// The mesh alone, filling the picture.
Style3 meshOnly() {
  Style3 s;
  s.showLegend = false;
  s.showTitle = false;
  return s;
}

// Pixels that are not the white background.
std::size_t meshPixels(const Image& image) {
  std::size_t n = 0;
  for (std::size_t i = 0; i + 3 < image.rgba.size(); i += 4)
    n += image.rgba[i] != 255 || image.rgba[i + 1] != 255 || image.rgba[i + 2] != 255 ? 1 : 0;
  return n;
}

Image drawWith(MeshRenderer3& r, const View3& view, const Style3& style) {
  r.draw(view, style, kW, kH);
  return readPixels(kW, kH);
}

TEST(MeshRenderer3Background, DrawsTheSamePicturesAsBuildingAtDraw) {
  OffscreenContext context(kW, kH);
  const Scene s = latticeScene(4);
  std::vector<double> other(s.mesh->tets.size(), 10.0);
  MeshRenderer3 here, behind;
  behind.buildInBackground(true);
  here.setMesh(s.mesh, s.neighbours, *s.values);
  behind.setMesh(s.mesh, s.neighbours, *s.values);
  Style3 style = meshOnly();
  const View3 view = fitView3(here.bounds(), style, kW, kH);

  // The first draw waits for its triangles.
  const Image first = drawWith(behind, view, style);
  EXPECT_EQ(behind.geometryUploads(), 1u);
  EXPECT_GT(meshPixels(first), std::size_t(kW * kH / 10)); // the half cube the slice keeps
  EXPECT_EQ(first.rgba, drawWith(here, view, style).rgba);

  // A change is shown once finished; until then the old triangles are.
  style.geometry.slice.position = 0.3;
  here.setValues(other);
  behind.setValues(other);
  behind.finishGeometry(style.geometry);
  EXPECT_FALSE(behind.geometryPending());
  const Image changed = drawWith(behind, view, style);
  EXPECT_EQ(changed.rgba, drawWith(here, view, style).rgba);
  EXPECT_NE(changed.rgba, first.rgba);
  EXPECT_EQ(behind.visibleTets(), here.visibleTets());

  // Back to building at draw: the next draw is current at once.
  behind.buildInBackground(false);
  style.geometry.shrink = 1.0;
  EXPECT_EQ(drawWith(behind, view, style).rgba, drawWith(here, view, style).rgba);
}

TEST(MeshRenderer3Background, EventuallyShowsTheNewestStateWithoutBeingAsked) {
  OffscreenContext context(kW, kH);
  const Scene s = latticeScene(4);
  MeshRenderer3 here, behind;
  behind.buildInBackground(true);
  here.setMesh(s.mesh, s.neighbours, *s.values);
  behind.setMesh(s.mesh, s.neighbours, *s.values);
  Style3 style = meshOnly();
  const View3 view = fitView3(here.bounds(), style, kW, kH);
  drawWith(behind, view, style);
  style.geometry.slice.position = 0.7;
  const Image expected = drawWith(here, view, style);
  // Frames go on being drawn while a build is pending, as the window does.
  Image shown = drawWith(behind, view, style);
  for (int frame = 0; frame < 1000 && behind.geometryPending(); ++frame)
    shown = drawWith(behind, view, style);
  shown = drawWith(behind, view, style); // uploads what finished after the last frame
  EXPECT_FALSE(behind.geometryPending());
  EXPECT_EQ(shown.rgba, expected.rgba);
}

TEST(MeshRenderer3Background, SharedMeshesAreCheckedBeforeTheyReplaceTheOldOne) {
  OffscreenContext context(kW, kH);
  const Scene s = latticeScene(2);
  MeshRenderer3 r;
  r.buildInBackground(true);
  r.setMesh(s.mesh, s.neighbours, *s.values);
  const Box3 before = r.bounds();
  auto wrongCount = std::make_shared<const TetNeighbours>(s.neighbours->size() + 1);
  EXPECT_THROW(r.setMesh(s.mesh, wrongCount, {}), std::invalid_argument);
  auto bad = std::make_shared<TetMesh>(*s.mesh);
  bad->tets[0][0] = 999;
  bad->points.push_back({5, 5, 5});
  EXPECT_THROW(r.setMesh(bad, s.neighbours, {}), std::invalid_argument);
  EXPECT_THROW(r.setMesh(nullptr, s.neighbours, {}), std::invalid_argument);
  EXPECT_EQ(r.bounds().hi, before.hi);
  EXPECT_EQ(r.bounds().lo, before.lo);
}

} // namespace
