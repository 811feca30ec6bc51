#include "app/cli/scene_input.h"

#include "core/base/errors.h"
#include "core/io/mesh_io2.h"
#include "core/io/mesh_io3.h"
#include "core/io/point_io.h"
#include "core/io/poly_io.h"
#include "core/points/exact_scale.h"
#include "core/points/scenes.h"
#include "core/tri/cdt2.h"
#include "core/tri/input_mesh2.h"

#include <CLI/CLI.hpp>
#include <charconv>
#include <chrono>
#include <cmath>
#include <iostream>

namespace vdt {

void addSceneOptions(CLI::App& cmd, SceneOptions& opts) {
  auto* in = cmd.add_option(
      "--in", opts.in,
      "Point file (.xyz .txt .node), 2D mesh (.off .obj .ply), planar graph (.poly) or 3D mesh (.mesh .ele)");
  auto* random = cmd.add_option("--random", opts.random, "Generate N random points instead of reading a file")
                     ->check(CLI::Validator(
                         [](std::string& text) -> std::string {
                           // Before CLI11 converts it: "-5" would wrap to 2^64 - 5 in a size_t.
                           unsigned long long n = 0;
                           const auto r = std::from_chars(text.data(), text.data() + text.size(), n);
                           if (r.ec != std::errc() || r.ptr != text.data() + text.size() || n < 1 ||
                               n > kMaxRandomPoints)
                             return "'" + text.substr(0, 40) + "': expected a number of points from 1 to " +
                                    std::to_string(kMaxRandomPoints);
                           return "";
                         },
                         "1.." + std::to_string(kMaxRandomPoints)));
  in->excludes(random);
  cmd.add_option("--dim", opts.dim, "Dimension, 2 or 3 (default: follows the input)")
      ->check(CLI::IsMember({2, 3}));
  cmd.add_option("--domain", opts.domain, "disk, disk-ring, square (2D); cube, cube-shell (3D)")
      ->check(CLI::IsMember({"disk", "disk-ring", "square", "cube", "cube-shell"}));
  cmd.add_option("--seed", opts.seed, "Random seed of the scene")->capture_default_str();
  cmd.add_flag(
      "--retriangulate", opts.retriangulate,
      "A mesh file: triangulate its points (Delaunay, convex hull) instead of improving the mesh as it "
      "is, with its boundary, holes and cavities");
  cmd.add_option("--delaunay", opts.delaunay,
                 "3D construction: incremental (Bowyer-Watson) | quickhull (the thesis' lifted hull)")
      ->capture_default_str()
      ->check(CLI::IsMember({"incremental", "quickhull"}));
}

int sceneDimension(const SceneOptions& opts) {
  if (opts.dim != 0)
    return opts.dim;
  if (opts.in.empty())
    return opts.domain.empty() ? 2 : sceneDimension(opts.domain);
  if (isMesh3File(opts.in)) // before isMesh2Path: .msh is either
    return 3;
  if (isMesh2Path(opts.in) || isPolyPath(opts.in))
    return 2;
  return readPoints(opts.in).dim;
}

namespace {

[[noreturn]] void wrongDimension(const std::string& what, int dim) {
  throw InputError(what + " is " + std::to_string(dim) + "D but --dim " + std::to_string(5 - dim) +
                   " was given");
}

void requireScene(const SceneOptions& opts) {
  if (opts.in.empty() && opts.random == 0)
    throw InputError("no scene: give --in FILE or --random N");
}

std::string describe(const SceneSpec& spec) {
  return spec.domain + ", " + std::to_string(spec.n) + " points, seed " + std::to_string(spec.seed);
}

// Runs the Delaunay construction build() into `out` (a SceneMesh2 or
// SceneMesh3 with its description set), naming the scene in its errors,
// and warns on stderr about merged duplicates.
// build(out.mesh) builds the mesh where it is (a 2D mesh has no real move)
// and returns its construction's stats.
template <class Scene, class Build> void triangulateInto(Scene& out, Build&& build) {
  const auto stats = [&] {
    try {
      return build(out.mesh);
    } catch (const InputError& e) {
      throw InputError(out.description + ": " + e.what());
    }
  }();
  if (stats.duplicates > 0)
    std::cerr << "warning: " << out.description << ": merged " << stats.duplicates << " duplicate point"
              << (stats.duplicates == 1 ? "" : "s") << "\n";
  out.inputPoints = stats.inputPoints;
  out.duplicates = stats.duplicates;
}

template <class Vec> int normaliseSpan(std::span<Vec> points, const std::string& what) {
  const int k = safeScaleExponent<Vec>(points);
  if (!scaleExactly(points, k))
    throw InputError(what +
                     ": the coordinates span too many orders of magnitude to be scaled into vdt's "
                     "working range by one power of two without rounding (the largest is about 2^" +
                     std::to_string(kSafeScale - 1 - k) +
                     " and some nonzero ones would fall below 2^-1022); vdt handles any set whose "
                     "nonzero coordinates lie within a factor of about 2^1100 of each other");
  return k;
}

} // namespace

int normaliseScale(std::span<glm::dvec2> points, const std::string& what) {
  return normaliseSpan(points, what);
}

int normaliseScale(std::span<glm::dvec3> points, const std::string& what) {
  return normaliseSpan(points, what);
}

int normaliseScale(Mesh2& mesh, const std::string& what) {
  std::vector<glm::dvec2> pts;
  pts.reserve(mesh.n_vertices());
  for (auto v : mesh.vertices())
    pts.push_back(pos2(mesh, v));
  const int k = normaliseScale(std::span(pts), what);
  if (k != 0)
    for (auto v : mesh.vertices())
      mesh.set_point(
          v, {pts[static_cast<std::size_t>(v.idx())].x, pts[static_cast<std::size_t>(v.idx())].y, 0.0});
  return k;
}

const Mesh2& inInputUnits(const Mesh2& mesh, int k, Mesh2& storage) {
  if (k == 0)
    return mesh;
  storage = mesh;
  for (auto v : storage.vertices()) {
    const auto p = storage.point(v);
    storage.set_point(v, {std::ldexp(p[0], -k), std::ldexp(p[1], -k), p[2]});
  }
  return storage;
}

void toInputUnits(TetMesh& mesh, int k) {
  scaleBy(std::span(mesh.points), -k);
}

SceneMesh2 loadScene2(const SceneOptions& opts) {
  requireScene(opts);
  std::vector<glm::dvec2> pts;
  SceneMesh2 out;
  if (!opts.in.empty()) {
    if (isMesh3File(opts.in))
      wrongDimension(opts.in, 3);
    if (isPolyPath(opts.in)) { // a planar straight-line graph: its constrained Delaunay mesh
      Pslg pslg = readPoly(opts.in);
      out.scaleExponent = normaliseScale(std::span(pslg.points), opts.in);
      scaleBy(std::span(pslg.holes), out.scaleExponent); // seeds of the holes: need not be exact
      Cdt2Result cdt = constrainedDelaunay2(std::move(pslg));
      if (cdt.stats.duplicatePoints > 0)
        std::cerr << "warning: " << opts.in << ": merged " << cdt.stats.duplicatePoints << " duplicate point"
                  << (cdt.stats.duplicatePoints == 1 ? "" : "s") << "\n";
      out.mesh = std::move(cdt.mesh);
      out.inputPoints = cdt.stats.inputPoints;
      out.duplicates = cdt.stats.duplicatePoints;
      out.description = opts.in;
      out.domain = true;
      return out;
    }
    if (isMesh2Path(opts.in) && !opts.retriangulate) {
      out.mesh = readMesh2(opts.in);
      out.scaleExponent = normaliseScale(out.mesh, opts.in);
      out.inputPoints = out.mesh.n_vertices();
      if (const std::size_t unused = prepareInputMesh2(out.mesh, opts.in))
        std::cerr << "warning: " << opts.in << ": dropped " << unused << " vertex"
                  << (unused == 1 ? "" : "es") << " used by no triangle\n";
      out.description = opts.in;
      out.domain = true;
      return out;
    }
    if (isMesh2Path(opts.in)) {
      const Mesh2 m = readMesh2(opts.in);
      for (auto v : m.vertices())
        pts.push_back(pos2(m, v));
    } else {
      const PointSet ps = readPoints(opts.in);
      if (ps.dim == 3 || opts.dim == 3)
        throw InputError(opts.in + ": the points are 3D; this path builds 2D meshes");
      for (const auto& p : ps.points)
        pts.emplace_back(p.x, p.y);
    }
    out.description = opts.in;
  } else {
    const int dim = opts.dim != 0 ? opts.dim : (opts.domain.empty() ? 2 : sceneDimension(opts.domain));
    if (dim == 3)
      throw InputError("the scene is 3D; this path builds 2D meshes");
    SceneSpec spec{opts.domain.empty() ? "disk" : opts.domain, opts.random, opts.seed};
    if (sceneDimension(spec.domain) != 2)
      wrongDimension("domain '" + spec.domain + "'", 3);
    for (const auto& p : makeScene(spec))
      pts.emplace_back(p.x, p.y);
    out.description = describe(spec);
  }
  out.scaleExponent = normaliseScale(std::span(pts), out.description);
  triangulateInto(out, [&](Mesh2& mesh) { return delaunay2Into(pts, mesh); });
  return out;
}

SceneMesh3 loadScene3(const SceneOptions& opts) {
  requireScene(opts);
  std::vector<glm::dvec3> pts;
  SceneMesh3 out;
  if (!opts.in.empty()) {
    if ((isMesh2Path(opts.in) && !isMesh3File(opts.in)) || isPolyPath(opts.in))
      wrongDimension(opts.in, 2);
    if (isMesh3Path(opts.in) && !opts.retriangulate) {
      const auto start = std::chrono::steady_clock::now();
      TetMesh file = readMesh3(opts.in);
      out.scaleExponent = normaliseScale(std::span(file.points), opts.in);
      try {
        out.mesh = TetComplex::fromTets(file.points, file.tets, file.region);
      } catch (const InputError& e) {
        throw InputError(opts.in + ": " + e.what() + " (vertices and tets counted from 0 in file order)");
      }
      out.mesh.setDomain(true);
      out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      out.inputPoints = file.points.size();
      out.description = opts.in;
      out.domain = true;
      out.groups.region = file.region;
      out.groups.faces = file.faces;
      out.groups.faceTag = file.faceTag;
      out.groups.names = file.names;
      return out;
    }
    if (isMesh3Path(opts.in)) {
      pts = readMesh3(opts.in).points;
    } else {
      pts = readPoints(opts.in).points; // 2D points (z = 0) are reported as coplanar below
    }
    out.description = opts.in;
  } else {
    SceneSpec spec{opts.domain.empty() ? "cube" : opts.domain, opts.random, opts.seed};
    if (sceneDimension(spec.domain) != 3)
      wrongDimension("domain '" + spec.domain + "'", 2);
    pts = makeScene(spec);
    out.description = describe(spec);
  }
  out.scaleExponent = normaliseScale(std::span(pts), out.description);
  const Delaunay3Method method =
      opts.delaunay == "quickhull" ? Delaunay3Method::QuickHull : Delaunay3Method::Incremental;
  triangulateInto(out, [&](TetComplex& mesh) {
    const auto start = std::chrono::steady_clock::now();
    Delaunay3Result dt = delaunay3(pts, method);
    out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    mesh = std::move(dt.mesh);
    return dt.stats;
  });
  return out;
}

} // namespace vdt
