#pragma once
// The scenes the panel tests draw: a Delaunay disk (2D) and a Delaunay cube
// (3D), the panel inputs each dimension's tests start with, and how many
// elements an index runs over.
#include "core/points/scenes.h"
#include "core/tet/delaunay3.h"
#include "core/tri/delaunay2.h"
#include "optim/report/evaluate2.h"
#include "ui/panels/panels2.h"
#include "ui/panels/panels3.h"

#include <memory>
#include <vector>

namespace vdt::ui {

inline Mesh2 diskMesh(std::size_t n, std::uint64_t seed) {
  std::vector<glm::dvec2> pts;
  for (const auto& p : makeScene({"disk", n, seed}))
    pts.push_back({p.x, p.y});
  return delaunay2(pts).mesh;
}

// 200 random points in the disk, iteration 0 of a scene.
struct Disk2 {
  static constexpr int kDim = 2;
  static constexpr const char* kOtherDimensionDomain = "cube";
  static int elementCount(const Snapshot2& s) { return int(s.triangles.size()); }
  static PanelInputs<2> inputs() {
    const Mesh2 mesh = diskMesh(200, 1);
    const double energy = evaluate2(mesh).energy;
    PanelInputs<2> in;
    in.snapshot = std::make_shared<const Snapshot2>(Snapshot2::of(mesh, 0, energy));
    in.status.hasScene = true;
    in.status.initial.energy = energy;
    in.status.energy = energy;
    return in;
  }
};

// 300 random points in the cube, iteration 0 of a scene, half its tets shown.
struct Cube3 {
  static constexpr int kDim = 3;
  static constexpr const char* kOtherDimensionDomain = "disk-ring";
  static int elementCount(const Snapshot3& s) { return int(s.mesh->tets.size()); }
  static PanelInputs<3> inputs() {
    const auto s = std::make_shared<const Snapshot3>(
        Snapshot3::of(delaunay3(makeScene({"cube", 300, 1})).mesh, 0, 123.0));
    PanelInputs<3> in;
    in.snapshot = s;
    in.status.hasScene = true;
    in.status.initial.energy = 123.0;
    in.status.energy = 123.0;
    in.status.initial.minAngleDeg = s->quality.dihedralMinDeg;
    in.shownElements = s->quality.simplices / 2;
    return in;
  }
};

} // namespace vdt::ui
