// The result shape both validators fill: every problem counted, the first
// few listed, then one line for the rest.
#include "core/base/validation.h"

#include <gtest/gtest.h>

#include <string>

namespace vdt {
namespace {

TEST(ValidationReport, NoProblemIsOk) {
  const Validation v = ValidationReport().finish();
  EXPECT_TRUE(v.ok);
  EXPECT_TRUE(v.problems.empty());
  EXPECT_EQ(v.firstProblem(), "");
  EXPECT_EQ(v.notDelaunay, 0u);
  EXPECT_EQ(v.notPositive, 0u);
}

TEST(ValidationReport, ProblemsAreListedInOrderAndCounted) {
  ValidationReport rep;
  rep.add("first");
  rep.addNotPositive("second");
  rep.addNotDelaunay("third");
  rep.addNotDelaunay("fourth");
  EXPECT_EQ(rep.count(), 4u);
  const Validation v = std::move(rep).finish();
  EXPECT_FALSE(v.ok);
  EXPECT_EQ(v.problems, (std::vector<std::string>{"first", "second", "third", "fourth"}));
  EXPECT_EQ(v.firstProblem(), "first");
  EXPECT_EQ(v.notPositive, 1u);
  EXPECT_EQ(v.notDelaunay, 2u);
}

TEST(ValidationReport, BeyondTheListedOnesOneLineSaysHowManyMore) {
  for (std::size_t n : {ValidationReport::kMaxListed, ValidationReport::kMaxListed + 1, std::size_t{250}}) {
    ValidationReport rep;
    for (std::size_t k = 0; k < n; ++k)
      rep.addNotPositive("problem " + std::to_string(k));
    EXPECT_EQ(rep.count(), n);
    const Validation v = std::move(rep).finish();
    EXPECT_EQ(v.notPositive, n) << "every problem is counted, listed or not";
    if (n <= ValidationReport::kMaxListed) {
      EXPECT_EQ(v.problems.size(), n);
      continue;
    }
    ASSERT_EQ(v.problems.size(), ValidationReport::kMaxListed + 1);
    EXPECT_EQ(v.problems[ValidationReport::kMaxListed - 1],
              "problem " + std::to_string(ValidationReport::kMaxListed - 1));
    EXPECT_EQ(v.problems.back(),
              "... and " + std::to_string(n - ValidationReport::kMaxListed) + " more problems");
  }
}

} // namespace
} // namespace vdt
