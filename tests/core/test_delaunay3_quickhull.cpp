// The thesis' QuickHull construction of the 3D Delaunay tetrahedralisation:
// agreement with qhull's qdelaunay on random sets, exact validity of the
// complex (orientation, adjacency, empty spheres, volume), grids with every
// cube cospherical, independence of the input order, and bad input.
#include "core/base/errors.h"
#include "core/exact/predicates.h"
#include "core/exact/predicates_sos.h"
#include "core/tet/delaunay3.h"
#include "core/tet/delaunay3_quickhull.h"
#include "core/tet/delaunay3_quickhull_detail.h"
#include "core/tet/validate3.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numeric>
#include <random>
#include <sstream>
#include <string>

namespace vdt {
namespace {

using predicates::orient3d;
using Tet = std::array<VertexId, 4>;

constexpr const char* kQdelaunay = "/usr/bin/qdelaunay";
constexpr const char* kQconvex = "/usr/bin/qconvex";

std::vector<glm::dvec3> randomPoints(std::size_t n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<glm::dvec3> p(n);
  for (auto& q : p)
    q = {u(rng), u(rng), u(rng)};
  return p;
}

std::vector<glm::dvec3> lattice(int m) {
  std::vector<glm::dvec3> p;
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < m; ++j)
      for (int k = 0; k < m; ++k)
        p.push_back({double(i), double(j), double(k)});
  return p;
}

// Sorted vertex sets of the finite tets, sorted: comparable across methods.
std::vector<Tet> tetSet(const TetComplex& mesh) {
  std::vector<Tet> s = mesh.finiteTets();
  for (Tet& t : s)
    std::sort(t.begin(), t.end());
  std::sort(s.begin(), s.end());
  return s;
}

double tetVolume(const TetComplex& m, const Tet& t) {
  const glm::dvec3 a = m.point(t[0]);
  const glm::dvec3 u = m.point(t[1]) - a, v = m.point(t[2]) - a, w = m.point(t[3]) - a;
  // orient3d's sign convention: det[a−d, b−d, c−d] > 0 for positive tets.
  return -(u.x * (v.y * w.z - v.z * w.y) - u.y * (v.x * w.z - v.z * w.x) + u.z * (v.x * w.y - v.y * w.x)) /
         6.0;
}

double volumeSum(const TetComplex& m) {
  double s = 0.0;
  for (const Tet& t : m.finiteTets())
    s += tetVolume(m, t);
  return s;
}

// --- qhull ------------------------------------------------------------------

std::string writeQhullInput(const std::vector<glm::dvec3>& pts) {
  char name[] = "/tmp/vdt_qhull_XXXXXX";
  const int fd = mkstemp(name);
  if (fd < 0)
    return {};
  close(fd);
  std::ofstream out(name);
  out.precision(17);
  out << "3\n" << pts.size() << "\n";
  for (const auto& p : pts)
    out << p.x << ' ' << p.y << ' ' << p.z << '\n';
  return name;
}

std::string runTool(const std::string& command) {
  std::string text;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe)
    return text;
  char buf[4096];
  std::size_t n;
  while ((n = fread(buf, 1, sizeof buf, pipe)) > 0)
    text.append(buf, n);
  pclose(pipe);
  return text;
}

// qdelaunay's tets as sorted vertex sets (0-based input indices).
std::vector<Tet> qhullTets(const std::vector<glm::dvec3>& pts) {
  const std::string file = writeQhullInput(pts);
  std::istringstream in(runTool(std::string(kQdelaunay) + " Qt i < " + file + " 2>/dev/null"));
  std::remove(file.c_str());
  std::size_t count = 0;
  in >> count;
  std::vector<Tet> tets(count);
  for (Tet& t : tets) {
    for (VertexId& v : t)
      in >> v;
    std::sort(t.begin(), t.end());
  }
  EXPECT_TRUE(static_cast<bool>(in)) << "qdelaunay output could not be parsed";
  std::sort(tets.begin(), tets.end());
  return tets;
}

// qconvex's hull volume and extreme points.
double qhullVolume(const std::vector<glm::dvec3>& pts, std::vector<VertexId>& extreme) {
  const std::string file = writeQhullInput(pts);
  std::istringstream fs(runTool(std::string(kQconvex) + " FS < " + file + " 2>/dev/null"));
  std::istringstream fx(runTool(std::string(kQconvex) + " Fx < " + file + " 2>/dev/null"));
  std::remove(file.c_str());
  int zero = 0, two = 0;
  double area = 0.0, volume = -1.0;
  fs >> zero >> two >> area >> volume;
  std::size_t n = 0;
  fx >> n;
  extreme.resize(n);
  for (VertexId& v : extreme)
    fx >> v;
  std::sort(extreme.begin(), extreme.end());
  return volume;
}

bool toolsPresent() {
  return access(kQdelaunay, X_OK) == 0 && access(kQconvex, X_OK) == 0;
}

// --- The complex ------------------------------------------------------------

// Exact structural checks: live neighbours sharing exactly the face,
// symmetric adjacency, positive finite tets, ghosts with one infinite vertex
// facing away from a finite neighbour, valid vertex→tet links, hull flags.
void expectValidComplex(const TetComplex& m) {
  std::size_t flat = 0, negative = 0, asym = 0, badGhost = 0, badFace = 0;
  for (TetId t = 0; t < m.tetSlots(); ++t) {
    if (!m.isLive(t))
      continue;
    const Tet& v = m.tetVertices(t);
    for (int i = 0; i < 4; ++i) {
      const TetId n = m.tetNeighbors(t)[i];
      if (n >= m.tetSlots() || !m.isLive(n) || m.neighborIndex(n, t) < 0) {
        ++asym;
        continue;
      }
      // The neighbour holds the three face vertices and not vertex i.
      int shared = 0;
      for (int j = 0; j < 4; ++j)
        if (j != i && m.indexOf(n, v[j]) >= 0)
          ++shared;
      if (shared != 3 || m.indexOf(n, v[i]) >= 0)
        ++badFace;
    }
    const int k = m.infiniteIndex(t);
    if (k < 0) {
      const int o = orient3d(m.point(v[0]), m.point(v[1]), m.point(v[2]), m.point(v[3]));
      flat += o == 0 ? 1 : 0;
      negative += o < 0 ? 1 : 0;
      continue;
    }
    int infinite = 0;
    for (VertexId x : v)
      infinite += x == kInfinite ? 1 : 0;
    const TetId inner = m.tetNeighbors(t)[k];
    if (infinite != 1 || inner >= m.tetSlots() || !m.isFinite(inner)) {
      ++badGhost;
      continue;
    }
    const int* f = kFaceVertex[k];
    if (orient3d(m.point(v[f[0]]), m.point(v[f[1]]), m.point(v[f[2]]), m.point(m.mirrorVertex(t, k))) >= 0)
      ++badGhost;
  }
  EXPECT_EQ(flat, 0u) << "flat finite tets";
  EXPECT_EQ(negative, 0u) << "negative finite tets";
  EXPECT_EQ(asym, 0u) << "asymmetric or dead neighbours";
  EXPECT_EQ(badFace, 0u) << "neighbours not sharing exactly the face";
  EXPECT_EQ(badGhost, 0u) << "ghost tets not facing away from the hull";

  std::vector<std::uint8_t> onHull(m.vertexCount(), 0);
  for (TetId t = 0; t < m.tetSlots(); ++t)
    if (m.isLive(t) && m.isGhost(t))
      for (VertexId x : m.tetVertices(t))
        if (x != kInfinite)
          onHull[x] = 1;
  std::size_t badLink = 0, badFlag = 0;
  for (VertexId v = 0; v < m.vertexCount(); ++v) {
    const TetId t = m.vertexTet(v);
    if (t == kNoTet || !m.isLive(t) || m.indexOf(t, v) < 0)
      ++badLink;
    if (m.isOnHull(v) != (onHull[v] != 0))
      ++badFlag;
  }
  EXPECT_EQ(badLink, 0u) << "vertexTet not pointing at a live tet holding the vertex";
  EXPECT_EQ(badFlag, 0u) << "boundary flags differ from the hull vertices";
}

// Every interior face is locally Delaunay under the perturbation, which for a
// complex with a convex hull means globally Delaunay.
void expectLocallyDelaunay(const TetComplex& m) {
  std::size_t bad = 0;
  for (TetId t = 0; t < m.tetSlots(); ++t) {
    if (!m.isFinite(t))
      continue;
    const Tet& v = m.tetVertices(t);
    for (int i = 0; i < 4; ++i) {
      if (!m.isFinite(m.tetNeighbors(t)[i]))
        continue;
      const VertexId q = m.mirrorVertex(t, i);
      if (predicates::insphereSoS(m.point(v[0]), m.point(v[1]), m.point(v[2]), m.point(v[3]), m.point(q)) > 0)
        ++bad;
    }
  }
  EXPECT_EQ(bad, 0u) << "faces not locally Delaunay";
}

// Brute force: no point strictly inside any circumsphere (exact, and also
// under the perturbation), and no point strictly beyond any hull face.
void expectEmptySpheresAndConvexHull(const TetComplex& m) {
  std::size_t inside = 0, insidePerturbed = 0, beyond = 0;
  for (TetId t = 0; t < m.tetSlots(); ++t) {
    if (!m.isLive(t))
      continue;
    const Tet& v = m.tetVertices(t);
    const int k = m.infiniteIndex(t);
    for (VertexId q = 0; q < m.vertexCount(); ++q) {
      if (m.indexOf(t, q) >= 0)
        continue;
      if (k >= 0) {
        const int* f = kFaceVertex[k];
        beyond += orient3d(m.point(v[f[0]]), m.point(v[f[1]]), m.point(v[f[2]]), m.point(q)) > 0 ? 1 : 0;
        continue;
      }
      const auto& P = m.points();
      inside += predicates::insphere(P[v[0]], P[v[1]], P[v[2]], P[v[3]], P[q]) > 0 ? 1 : 0;
      insidePerturbed += predicates::insphereSoS(P[v[0]], P[v[1]], P[v[2]], P[v[3]], P[q]) > 0 ? 1 : 0;
    }
  }
  EXPECT_EQ(inside, 0u) << "points strictly inside a circumsphere";
  EXPECT_EQ(insidePerturbed, 0u) << "points inside a perturbed circumsphere";
  EXPECT_EQ(beyond, 0u) << "points beyond a hull face";
}

TetComplex build(const std::vector<glm::dvec3>& pts, QuickHullCounters* counters = nullptr) {
  QuickHullCounters local;
  QuickHullCounters& c = counters ? *counters : local;
  TetComplex m = quickhullDelaunay3(pts, nullptr, &c);
  EXPECT_EQ(c.fallbackScans, 0u) << "a point saw no new facet (partition lemma broken)";
  return m;
}

// --- Tests ------------------------------------------------------------------

TEST(QuickHull3, QhullToolsArePresent) {
  // The cross-checks below need qhull (Debian qhull-bin): fail, never skip.
  EXPECT_TRUE(toolsPresent()) << kQdelaunay << " and " << kQconvex
                              << " are required (apt-get install qhull-bin)";
}

TEST(QuickHull3, RandomSetsEqualQdelaunay) {
  ASSERT_TRUE(toolsPresent());
  const std::size_t sizes[] = {100, 500, 2000, 5000};
  std::uint64_t seed = 11;
  for (std::size_t n : sizes)
    for (int rep = 0; rep < 2; ++rep, ++seed) {
      SCOPED_TRACE("n = " + std::to_string(n) + ", seed = " + std::to_string(seed));
      const auto pts = randomPoints(n, seed);
      const TetComplex m = build(pts);
      const auto ours = tetSet(m);
      const auto ref = qhullTets(pts);
      EXPECT_EQ(ours.size(), ref.size());
      EXPECT_TRUE(ours == ref) << "tet sets differ from qdelaunay";
    }
}

TEST(QuickHull3, RandomComplexIsValidAndFillsTheHull) {
  ASSERT_TRUE(toolsPresent());
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const auto pts = randomPoints(3000, seed);
    const TetComplex m = build(pts);
    expectValidComplex(m);
    expectLocallyDelaunay(m);
    std::vector<VertexId> extreme;
    const double hullVolume = qhullVolume(pts, extreme);
    EXPECT_NEAR(volumeSum(m), hullVolume, 1e-6 * hullVolume); // qconvex prints 16 digits
    std::vector<VertexId> ours;
    for (VertexId v = 0; v < m.vertexCount(); ++v)
      if (m.isOnHull(v))
        ours.push_back(v);
    EXPECT_EQ(ours, extreme) << "hull vertices differ from qconvex's";
  }
}

TEST(QuickHull3, SmallSetsHaveEmptySpheres) {
  for (std::uint64_t seed = 100; seed < 110; ++seed) {
    const auto pts = randomPoints(4 + seed % 7 * 20, seed);
    const TetComplex m = build(pts);
    expectValidComplex(m);
    expectEmptySpheresAndConvexHull(m);
  }
}

TEST(QuickHull3, SingleTetAndItsGhosts) {
  const std::vector<glm::dvec3> pts{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const TetComplex m = build(pts);
  EXPECT_EQ(m.finiteTetCount(), 1u);
  EXPECT_EQ(m.liveTetCount(), 5u);
  expectValidComplex(m);
  EXPECT_DOUBLE_EQ(volumeSum(m), 1.0 / 6.0);
}

TEST(QuickHull3, LatticesAreValidWithoutFlatTets) {
  for (int n : {2, 3, 5, 8}) {
    SCOPED_TRACE("lattice " + std::to_string(n));
    const auto pts = lattice(n);
    const TetComplex m = build(pts);
    expectValidComplex(m);
    expectLocallyDelaunay(m);
    const double cube = std::pow(n - 1.0, 3.0);
    EXPECT_NEAR(volumeSum(m), cube, 1e-9 * cube);
    for (VertexId v = 0; v < m.vertexCount(); ++v) {
      const auto& p = m.point(v);
      const bool face = p.x == 0 || p.y == 0 || p.z == 0 || p.x == n - 1 || p.y == n - 1 || p.z == n - 1;
      EXPECT_EQ(m.isOnHull(v), face) << "vertex " << v;
    }
    if (n <= 5)
      expectEmptySpheresAndConvexHull(m);
  }
}

TEST(QuickHull3, LatticeWithRandomInteriorPoints) {
  auto pts = lattice(6);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.0, 5.0);
  for (int i = 0; i < 300; ++i)
    pts.push_back({u(rng), u(rng), u(rng)});
  // Points on the cube's faces and edges, coplanar with hull faces.
  for (int i = 0; i < 60; ++i)
    pts.push_back({0.0, u(rng), u(rng)});
  for (int i = 0; i < 20; ++i)
    pts.push_back({u(rng), 5.0, 0.0});
  const TetComplex m = build(pts);
  expectValidComplex(m);
  expectLocallyDelaunay(m);
  expectEmptySpheresAndConvexHull(m);
  EXPECT_NEAR(volumeSum(m), 125.0, 125.0 * 1e-9);
}

TEST(QuickHull3, ResultDoesNotDependOnInputOrder) {
  std::mt19937_64 rng(9);
  for (int variant = 0; variant < 2; ++variant) {
    const auto pts = variant == 0 ? randomPoints(2000, 21) : lattice(5);
    std::vector<VertexId> perm(pts.size());
    std::iota(perm.begin(), perm.end(), VertexId{0});
    std::shuffle(perm.begin(), perm.end(), rng);
    std::vector<glm::dvec3> shuffled(pts.size());
    for (std::size_t i = 0; i < pts.size(); ++i)
      shuffled[i] = pts[perm[i]];
    const auto a = tetSet(build(pts));
    auto b = tetSet(build(shuffled));
    for (Tet& t : b) {
      for (VertexId& v : t)
        v = perm[v];
      std::sort(t.begin(), t.end());
    }
    std::sort(b.begin(), b.end());
    EXPECT_TRUE(a == b) << (variant == 0 ? "random" : "lattice") << " tets depend on the input order";
  }
}

TEST(QuickHull3, CoplanarAndCosphericalSpecialSets) {
  // Points on a sphere (all cospherical) and a cube's corners with its face
  // centres: ties everywhere, decided by the perturbation.
  std::vector<glm::dvec3> sphere;
  for (int i = -1; i <= 1; i += 2)
    for (int j = -1; j <= 1; j += 2)
      for (int k = -1; k <= 1; k += 2)
        sphere.push_back({double(i), double(j), double(k)});
  for (int s = -1; s <= 1; s += 2) {
    sphere.push_back({std::sqrt(3.0) * s, 0, 0}); // not exactly on the sphere: fine
    sphere.push_back({0, 0, 0.5 * s});
  }
  sphere.push_back({0, 0, 0});
  const TetComplex m = build(sphere);
  expectValidComplex(m);
  expectEmptySpheresAndConvexHull(m);
  expectLocallyDelaunay(m);
}

TEST(QuickHull3, DuplicatesAreLeftOutOfTheTriangulation) {
  auto pts = randomPoints(300, 4);
  const auto ref = tetSet(build(pts));
  auto withCopies = pts;
  for (std::size_t i = 0; i < 50; ++i)
    withCopies.push_back(pts[i * 3]);
  Delaunay3Stats stats;
  const TetComplex m = quickhullDelaunay3(withCopies, &stats);
  EXPECT_EQ(stats.duplicates, 50u);
  EXPECT_EQ(tetSet(m), ref);
  for (std::size_t i = pts.size(); i < withCopies.size(); ++i)
    EXPECT_EQ(m.vertexTet(static_cast<VertexId>(i)), kNoTet);
}

TEST(QuickHull3, CountsAreConsistent) {
  const auto pts = randomPoints(2000, 8);
  QuickHullCounters c;
  Delaunay3Stats stats;
  const TetComplex m = quickhullDelaunay3(pts, &stats, &c);
  EXPECT_EQ(stats.inputPoints, pts.size());
  EXPECT_EQ(c.processedPoints, pts.size() - 4); // every lifted point is a hull vertex
  EXPECT_GE(c.visibilityTests, c.partitionTests);
  EXPECT_EQ(c.fallbackScans, 0u);
  // Every tet ever made is either alive or was deleted in a visible set.
  EXPECT_EQ(c.facetsCreated, m.liveTetCount() + stats.cavityTets);
}

void expectValidates(const TetComplex& m) {
  const Validation v = validate3(m);
  std::string problems;
  for (const auto& p : v.problems)
    problems += p + "\n";
  EXPECT_TRUE(v.ok) << problems;
}

// Two independent constructions of the same (perturbed, hence unique)
// Delaunay tetrahedralisation.
TEST(QuickHull3, EqualsIncrementalAndValidates) {
  std::vector<std::vector<glm::dvec3>> sets{randomPoints(3000, 31), randomPoints(500, 32), lattice(5),
                                            lattice(8)};
  auto mixed = lattice(4);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0.0, 3.0);
  for (int i = 0; i < 100; ++i)
    mixed.push_back({u(rng), u(rng), u(rng)});
  sets.push_back(mixed);
  // Nearly cospherical: the floating filter fails often, exact stages decide.
  auto sphere = randomPoints(400, 33);
  for (auto& p : sphere)
    p /= std::sqrt(p.x * p.x + p.y * p.y + p.z * p.z);
  sphere.push_back({0, 0, 0});
  sets.push_back(sphere);
  for (std::size_t k = 0; k < sets.size(); ++k) {
    SCOPED_TRACE("set " + std::to_string(k));
    const TetComplex hull = build(sets[k]);
    expectValidates(hull);
    const Delaunay3Result inc = delaunay3(sets[k], Delaunay3Method::Incremental);
    ASSERT_EQ(inc.mesh.vertexCount(), sets[k].size());
    EXPECT_TRUE(tetSet(hull) == tetSet(inc.mesh)) << "quickhull and incremental tets differ";
    const Delaunay3Result viaApi = delaunay3(sets[k], Delaunay3Method::QuickHull);
    EXPECT_TRUE(tetSet(viaApi.mesh) == tetSet(hull));
    expectValidates(viaApi.mesh);
  }
}

TEST(QuickHull3, BadInputThrows) {
  const std::vector<glm::dvec3> three{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  EXPECT_THROW(quickhullDelaunay3(three), InputError);
  const std::vector<glm::dvec3> repeated{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 0, 0}, {0, 0, 0}};
  EXPECT_THROW(quickhullDelaunay3(repeated), InputError);
  std::vector<glm::dvec3> plane;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j)
      plane.push_back({double(i), double(j), 0.5 * i - 0.25 * j});
  EXPECT_THROW(quickhullDelaunay3(plane), InputError);
  std::vector<glm::dvec3> line;
  for (int i = 0; i < 10; ++i)
    line.push_back({double(i), 2.0 * i, -1.0 * i});
  EXPECT_THROW(quickhullDelaunay3(line), InputError);
  auto nan = randomPoints(10, 1);
  nan[3].y = std::nan("");
  EXPECT_THROW(quickhullDelaunay3(nan), InputError);
  EXPECT_THROW(quickhullDelaunay3(std::vector<glm::dvec3>{}), InputError);
}

} // namespace
} // namespace vdt
