// The evaluation both dimensions share (mesh_energy.h, corner_incidence.h),
// run with each kernel: the corner incidence lists every corner once in
// order, the energy is the compensated sum of the element energies in
// element order, the gradient is the per-vertex gather of the element
// gradients in incidence order and matches finite differences, results are
// bit-identical for any thread count, and a cancelled or inverted evaluation
// is reported as such.
#include "core/exact/predicates.h"
#include "core/points/scenes.h"
#include "core/tri/delaunay2.h"
#include "kuhn_grid_test_util.h"
#include "optim/energy/mesh_energy2.h"
#include "optim/energy/mesh_energy3.h"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <cmath>
#include <utility>

namespace vdt {
namespace {

// A Delaunay triangulation of `points` random points in the unit disk.
struct Triangles {
  using Kernel = TriangleKernel;
  TriangleSoup soup;
  std::vector<glm::dvec2> pos;

  explicit Triangles(std::size_t points) {
    std::vector<glm::dvec2> xy;
    for (const auto& p : makeScene({"disk", points, 11}))
      xy.push_back({p.x, p.y});
    soup = TriangleSoup::fromMesh(delaunay2(xy).mesh);
    pos = soup.pos;
  }
  static Triangles small() { return Triangles(60); }
  static Triangles large() { return Triangles(4000); } // about 8000 triangles: several blocks
};

// The Kuhn grid of n³ cubes, interior vertices jittered, every tet turned
// positive.
struct Tets {
  using Kernel = TetKernel;
  TetSoup soup;
  std::vector<glm::dvec3> pos;

  explicit Tets(int n) : pos(testing::kuhnGridPoints(n)) {
    testing::jitterInterior(pos, n, 0.2, 12);
    std::vector<std::array<std::uint32_t, 4>> tets = testing::kuhnGridTets(n);
    for (auto& t : tets)
      if (predicates::orient3d(pos[t[0]], pos[t[1]], pos[t[2]], pos[t[3]]) < 0)
        std::swap(t[0], t[1]);
    soup = TetSoup::fromTets(pos.size(), tets);
  }
  static Tets small() { return Tets(3); }
  static Tets large() { return Tets(8); } // 3072 tets: several blocks
};

template <class Mesh> class MeshEnergyBothDimensions : public ::testing::Test {};
using Dimensions = ::testing::Types<Triangles, Tets>;
TYPED_TEST_SUITE(MeshEnergyBothDimensions, Dimensions);

TYPED_TEST(MeshEnergyBothDimensions, IncidenceListsEveryCornerOnceInOrder) {
  using Kernel = typename TypeParam::Kernel;
  constexpr std::uint32_t K = Kernel::kCorners;
  const TypeParam m = TypeParam::small();
  const auto& s = m.soup;
  const auto& elements = Kernel::elements(s);
  ASSERT_EQ(s.numVertices(), m.pos.size());
  ASSERT_EQ(s.incStart.size(), m.pos.size() + 1);
  std::vector<int> seen(K * elements.size(), 0);
  for (std::uint32_t v = 0; v < s.numVertices(); ++v)
    for (std::uint32_t i = s.incStart[v]; i < s.incStart[v + 1]; ++i) {
      const std::uint32_t corner = s.incCorner[i];
      ASSERT_LT(corner, seen.size());
      EXPECT_EQ(elements[corner / K][corner % K], v);
      if (i > s.incStart[v]) {
        EXPECT_LT(s.incCorner[i - 1], corner);
      }
      ++seen[corner];
    }
  EXPECT_TRUE(std::all_of(seen.begin(), seen.end(), [](int k) { return k == 1; }));
}

TYPED_TEST(MeshEnergyBothDimensions, EnergyIsTheCompensatedSumInElementOrder) {
  using Kernel = typename TypeParam::Kernel;
  const TypeParam m = TypeParam::small();
  std::vector<double> each;
  for (const auto& e : Kernel::elements(m.soup))
    each.push_back(Kernel::energy(m.pos, e));
  typename MeshEnergy<Kernel>::Workspace ws;
  const double e = MeshEnergy<Kernel>::energy(m.soup, m.pos, ws);
  EXPECT_EQ(e, compensatedSum(each));
  EXPECT_GT(e, 0.0);
  std::vector<typename Kernel::Vec> grad;
  EXPECT_EQ(MeshEnergy<Kernel>::energyGradient(m.soup, m.pos, ws, grad), e); // line searches compare the two
}

TYPED_TEST(MeshEnergyBothDimensions, GradientIsTheGatherInIncidenceOrder) {
  using Kernel = typename TypeParam::Kernel;
  using Vec = typename Kernel::Vec;
  constexpr std::uint32_t K = Kernel::kCorners;
  const TypeParam m = TypeParam::small();
  typename MeshEnergy<Kernel>::Workspace ws;
  std::vector<Vec> grad;
  MeshEnergy<Kernel>::energyGradient(m.soup, m.pos, ws, grad);
  ASSERT_EQ(grad.size(), m.pos.size());
  const auto& elements = Kernel::elements(m.soup);
  for (std::uint32_t v = 0; v < m.soup.numVertices(); ++v) {
    Vec g(0.0);
    for (std::uint32_t i = m.soup.incStart[v]; i < m.soup.incStart[v + 1]; ++i) {
      const std::uint32_t corner = m.soup.incCorner[i];
      g += Kernel::energyGradient(m.pos, elements[corner / K]).grad[corner % K];
    }
    EXPECT_EQ(grad[v], g) << v; // same order: bit for bit
  }
}

TYPED_TEST(MeshEnergyBothDimensions, GradientMatchesFiniteDifferencesOfTheTotal) {
  using Kernel = typename TypeParam::Kernel;
  const TypeParam m = TypeParam::small();
  typename MeshEnergy<Kernel>::Workspace ws;
  std::vector<typename Kernel::Vec> grad;
  MeshEnergy<Kernel>::energyGradient(m.soup, m.pos, ws, grad);
  std::vector<typename Kernel::Vec> p = m.pos;
  const double h = 1e-6;
  double worst = 0.0, largest = 0.0;
  for (std::size_t v = 0; v < p.size(); ++v)
    for (int a = 0; a < p[v].length(); ++a) {
      const double x = p[v][a];
      p[v][a] = x + h;
      const double ep = MeshEnergy<Kernel>::energy(m.soup, p, ws);
      p[v][a] = x - h;
      const double em = MeshEnergy<Kernel>::energy(m.soup, p, ws);
      p[v][a] = x;
      worst = std::max(worst, std::abs((ep - em) / (2 * h) - grad[v][a]));
      largest = std::max(largest, std::abs(grad[v][a]));
    }
  EXPECT_GT(largest, 1e-3); // a random or jittered mesh is not at a critical point
  EXPECT_LT(worst, 1e-7 * largest) << "largest " << largest;
}

TYPED_TEST(MeshEnergyBothDimensions, BitIdenticalForAnyThreadCount) {
  using Kernel = typename TypeParam::Kernel;
  using Vec = typename Kernel::Vec;
  const TypeParam m = TypeParam::large();
  ASSERT_GT(Kernel::elements(m.soup).size(), 2 * Kernel::kElementGrain);
  double energy1 = 0.0;
  std::vector<Vec> grad1;
  for (int threads : {1, 2, 4}) {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, std::size_t(threads));
    typename MeshEnergy<Kernel>::Workspace ws;
    std::vector<Vec> grad;
    const double e = MeshEnergy<Kernel>::energyGradient(m.soup, m.pos, ws, grad);
    EXPECT_EQ(MeshEnergy<Kernel>::energy(m.soup, m.pos, ws), e) << threads << " threads";
    if (threads == 1) {
      energy1 = e;
      grad1 = grad;
    }
    EXPECT_EQ(e, energy1) << threads << " threads";
    EXPECT_EQ(grad, grad1) << threads << " threads";
  }
}

TYPED_TEST(MeshEnergyBothDimensions, MirroredMeshIsNotPositive) {
  using Kernel = typename TypeParam::Kernel;
  const TypeParam m = TypeParam::small();
  EXPECT_TRUE(MeshEnergy<Kernel>::allPositive(m.soup, m.pos));
  std::vector<typename Kernel::Vec> mirrored = m.pos;
  for (auto& p : mirrored)
    p.x = -p.x; // exact: every element's orientation flips
  EXPECT_FALSE(MeshEnergy<Kernel>::allPositive(m.soup, mirrored));
  const std::atomic<bool> cancel{true};
  EXPECT_FALSE(MeshEnergy<Kernel>::allPositive(m.soup, m.pos, &cancel));
}

TYPED_TEST(MeshEnergyBothDimensions, CancelledEvaluationReturnsPromptly) {
  using Kernel = typename TypeParam::Kernel;
  const TypeParam m = TypeParam::large();
  const std::atomic<bool> cancel{true};
  typename MeshEnergy<Kernel>::Workspace ws;
  ws.cancel = &cancel;
  std::vector<typename Kernel::Vec> grad;
  MeshEnergy<Kernel>::energyGradient(m.soup, m.pos, ws, grad); // value meaningless; must not hang or crash
  EXPECT_EQ(grad.size(), m.pos.size());
  EXPECT_TRUE(ws.cancelled());
}

TEST(CompensatedSum, KeepsWhatAPlainSumLoses) {
  const std::vector<double> v = {1e16, 1.0, -1e16, 1.0};
  double plain = 0.0;
  for (double x : v)
    plain += x;
  EXPECT_EQ(plain, 1.0); // the first 1 is lost against 1e16
  EXPECT_EQ(compensatedSum(v), 2.0);
}

} // namespace
} // namespace vdt
