// Duplicate merging, the step before both Delaunay constructions: exact
// duplicates go, first occurrences stay in input order, near-duplicates stay.
#include "core/points/merge_duplicates.h"
#include "core/tet/delaunay3.h"
#include "core/tri/delaunay2.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace vdt {
namespace {

using glm::dvec2;
using glm::dvec3;

TEST(MergeDuplicates, ExactDuplicatesGoToTheirFirstOccurrenceInInputOrder2) {
  const std::vector<dvec2> in{{3, 1}, {0, 0}, {3, 1}, {2, 5}, {0, 0}, {3, 1}, {1, 1}};
  const MergedPoints<dvec2> m = mergeDuplicates(in);
  EXPECT_EQ(m.points, (std::vector<dvec2>{{3, 1}, {0, 0}, {2, 5}, {1, 1}}));
  EXPECT_EQ(m.indexOf, (std::vector<std::uint32_t>{0, 1, 0, 2, 1, 0, 3}));
  EXPECT_EQ(m.duplicates, 3u);
}

TEST(MergeDuplicates, ExactDuplicatesGoToTheirFirstOccurrenceInInputOrder3) {
  const std::vector<dvec3> in{{1, 2, 3}, {1, 2, 4}, {1, 2, 3}, {0, 2, 3}, {1, 2, 4}};
  const MergedPoints<dvec3> m = mergeDuplicates(in);
  EXPECT_EQ(m.points, (std::vector<dvec3>{{1, 2, 3}, {1, 2, 4}, {0, 2, 3}}));
  EXPECT_EQ(m.indexOf, (std::vector<std::uint32_t>{0, 1, 0, 2, 1}));
  EXPECT_EQ(m.duplicates, 2u);
}

TEST(MergeDuplicates, PointsOneUlpApartAndPointsSharingCoordinatesAreKept) {
  const double x = 0.1, next = std::nextafter(x, 1.0);
  // Equal in two coordinates, or in every coordinate but one by one ulp.
  const std::vector<dvec3> in{{x, x, x}, {x, x, next}, {x, next, x}, {next, x, x}, {x, x, -x}};
  const MergedPoints<dvec3> m = mergeDuplicates(in);
  EXPECT_EQ(m.points, in);
  EXPECT_EQ(m.duplicates, 0u);
  for (std::uint32_t i = 0; i < in.size(); ++i)
    EXPECT_EQ(m.indexOf[i], i);

  const std::vector<dvec2> tiny{{0, 0}, {std::numeric_limits<double>::denorm_min(), 0}, {0, 1e-300}};
  EXPECT_EQ(mergeDuplicates(tiny).points, tiny);
}

TEST(MergeDuplicates, MinusZeroIsZero) {
  const std::vector<dvec2> in{{-0.0, 1}, {0.0, 1}};
  const MergedPoints<dvec2> m = mergeDuplicates(in);
  ASSERT_EQ(m.points.size(), 1u);
  EXPECT_TRUE(std::signbit(m.points[0].x)) << "the first occurrence is the one kept";
  EXPECT_EQ(m.indexOf, (std::vector<std::uint32_t>{0, 0}));
  EXPECT_EQ(m.duplicates, 1u);
}

TEST(MergeDuplicates, EmptyAndDistinctInputsComeBackAsTheyAre) {
  const MergedPoints<dvec2> none = mergeDuplicates(std::vector<dvec2>{});
  EXPECT_TRUE(none.points.empty());
  EXPECT_TRUE(none.indexOf.empty());
  EXPECT_EQ(none.duplicates, 0u);

  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<dvec3> in(2000);
  for (auto& p : in)
    p = {u(rng), u(rng), u(rng)};
  const MergedPoints<dvec3> m = mergeDuplicates(in);
  EXPECT_EQ(m.points, in);
  EXPECT_EQ(m.duplicates, 0u);
}

TEST(MergeDuplicates, ManyCopiesOfFewPointsMapToTheFirstCopy) {
  std::mt19937_64 rng(5);
  std::uniform_int_distribution<int> pick(0, 9);
  std::vector<dvec2> in(3000);
  for (auto& p : in)
    p = {double(pick(rng)), 0.5};
  const MergedPoints<dvec2> m = mergeDuplicates(in);
  EXPECT_EQ(m.duplicates, in.size() - m.points.size());
  EXPECT_LE(m.points.size(), 10u);
  for (std::size_t i = 0; i < in.size(); ++i) {
    ASSERT_LT(m.indexOf[i], m.points.size());
    EXPECT_EQ(m.points[m.indexOf[i]], in[i]) << i;
    // Index j is the first occurrence: no earlier input point equals it.
    const std::uint32_t j = m.indexOf[i];
    for (std::size_t k = 0; k < i; ++k)
      if (in[k] == in[i]) {
        EXPECT_EQ(m.indexOf[k], j);
        break;
      }
  }
  for (std::size_t a = 0; a < m.points.size(); ++a)
    for (std::size_t b = 0; b < a; ++b)
      EXPECT_NE(m.points[a], m.points[b]);
}

// Both constructions report the merge and number vertices by first occurrence.
TEST(MergeDuplicates, TheDelaunayConstructionsUseIt) {
  const std::vector<dvec2> in2{{0, 0}, {1, 0}, {0, 0}, {0, 1}, {1, 0}, {1, 1}};
  const Delaunay2Result d2 = delaunay2(in2);
  EXPECT_EQ(d2.stats.duplicates, 2u);
  EXPECT_EQ(d2.vertexOfInput, mergeDuplicates(in2).indexOf);
  EXPECT_EQ(d2.mesh.n_vertices(), 4u);

  const std::vector<dvec3> in3{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 0, 0}, {0, 0, 1}, {0, 0, 0}};
  for (Delaunay3Method method : {Delaunay3Method::Incremental, Delaunay3Method::QuickHull}) {
    const Delaunay3Result d3 = delaunay3(in3, method);
    EXPECT_EQ(d3.stats.duplicates, 2u);
    EXPECT_EQ(d3.vertexOfInput, mergeDuplicates(in3).indexOf);
    EXPECT_EQ(d3.mesh.finiteTets().size(), 1u);
  }
}

} // namespace
} // namespace vdt
