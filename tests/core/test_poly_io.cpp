// Triangle's .poly: the sections read into a Pslg (numbering, comments,
// attributes, markers, the sibling .node, regions), the files under
// tests/data triangulated, and every kind of malformed line an InputError
// "FILE:LINE: message" that says what is wrong.
#include "core/base/errors.h"
#include "core/io/poly_io.h"
#include "core/tri/cdt2.h"

#include "cdt_test_util.h"
#include "temp_dir_test.h"

#include <gtest/gtest.h>

#include <string>

namespace vdt {
namespace {

class PolyIo : public testing::TempDirTest {
protected:
  std::string errorOf(const std::string& content, const std::string& name = "bad.poly") {
    const std::string path = write(name, content);
    try {
      readPoly(path);
    } catch (const InputError& e) {
      return e.what();
    }
    ADD_FAILURE() << "no InputError for:\n" << content;
    return {};
  }

  // The error starts at FILE:LINE and says `what`.
  void expectError(const std::string& content, long line, const std::string& what) {
    const std::string m = errorOf(content);
    const std::string at = (dir_ / "bad.poly").string() + ":" + std::to_string(line) + ": ";
    EXPECT_EQ(m.rfind(at, 0), 0u) << m;
    EXPECT_NE(m.find(what), std::string::npos) << m;
  }
};

const std::string kData = VDT_TEST_DATA;

TEST_F(PolyIo, IsPolyPathIgnoresCase) {
  EXPECT_TRUE(isPolyPath("a/b.poly"));
  EXPECT_TRUE(isPolyPath("B.POLY"));
  EXPECT_FALSE(isPolyPath("b.node"));
  EXPECT_FALSE(isPolyPath("poly"));
}

TEST_F(PolyIo, ReadsOneBasedPointsMarkersCommentsAndHoles) {
  const Pslg p = readPoly(kData + "/square_with_hole.poly");
  ASSERT_EQ(p.points.size(), 9u);
  EXPECT_EQ(p.points[0], glm::dvec2(0, 0));
  EXPECT_EQ(p.points[8], glm::dvec2(3.5, 0.5));
  ASSERT_EQ(p.segments.size(), 8u);
  EXPECT_EQ(p.segments[0], (std::array<std::uint32_t, 2>{0, 1})); // "1 1 2" in the file's numbering
  EXPECT_EQ(p.segments[7], (std::array<std::uint32_t, 2>{7, 4}));
  ASSERT_EQ(p.holes.size(), 1u);
  EXPECT_EQ(p.holes[0], glm::dvec2(2, 2));
  EXPECT_EQ(p.pointBase, 1u);
  EXPECT_EQ(p.segmentBase, 1u);
  ASSERT_EQ(p.segmentLine.size(), 8u);
  EXPECT_EQ(p.segmentLine[0], 17);
}

TEST_F(PolyIo, ZeroPointsMeansTheSiblingNodeFile) {
  const Pslg p = readPoly(kData + "/points_in_node.poly");
  ASSERT_EQ(p.points.size(), 4u);
  EXPECT_EQ(p.points[2], glm::dvec2(2, 2));
  EXPECT_EQ(p.segments.size(), 4u);
  EXPECT_TRUE(p.holes.empty());
  const std::string m = errorOf("0 2 0 0\n0 0\n0\n", "alone.poly");
  EXPECT_NE(m.find("alone.poly:1: 0 points: Triangle then reads them from"), std::string::npos) << m;
  EXPECT_NE(m.find("alone.node"), std::string::npos) << m;
}

TEST_F(PolyIo, TheDataFilesTriangulateToTheirDomains) {
  const Pslg square = readPoly(kData + "/square_with_hole.poly");
  const Cdt2Result r = constrainedDelaunay2(square);
  testing::expectConstrainedDelaunay(
      square, {{{0, 0}, {4, 0}, {4, 4}, {0, 4}}, {{{1, 1}, {3, 1}, {3, 3}, {1, 3}}}}, r, 0.0);
  const Pslg small = readPoly(kData + "/points_in_node.poly");
  testing::expectConstrainedDelaunay(small, {{{0, 0}, {2, 0}, {2, 2}, {0, 2}}, {}},
                                     constrainedDelaunay2(small), 0.0);
}

TEST_F(PolyIo, CrossingSegmentsNameBothWithTheFilesNumbersAndLines) {
  const std::string path = write("cross.poly", "4 2 0 0\n1 0 0\n2 2 0\n3 2 2\n4 0 2\n"
                                               "# two diagonals\n2 0\n1 1 3\n2 2 4\n0\n");
  const Pslg p = readPoly(path);
  try {
    constrainedDelaunay2(p);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_EQ(
        m.rfind(path + ":9: segment 2 (line 9: points 2 and 4) crosses segment 1 (line 8: points 1 and 3)",
                0),
        0u)
        << m;
  }
}

TEST_F(PolyIo, MalformedFilesAreInputErrorsAtTheirLine) {
  const std::string points = "3 2 0 0\n0 0 0\n1 1 0\n2 0 1\n";
  const std::string segments = "3 0\n0 0 1\n1 1 2\n2 2 0\n";
  EXPECT_NO_THROW(readPoly(write("good.poly", points + segments + "0\n")));

  expectError("3 3 0 0\n", 1, "the dimension must be 2");
  expectError("3 2 0 2\n", 1, "the number of boundary markers must be 0 or 1, found 2");
  expectError("3 2 0 0\n0 0 0\n1 1\n", 3, "expected 3 fields, found 2");
  expectError("3 2 0 0\n0 0 0\n1 x 0\n", 3, "'x' is not a number");
  expectError("3 2 0 0\n0 0 0\n1 nan 0\n", 3, "'nan' is not a finite number");
  expectError("3 2 0 0\n0 0 0\n2 1 0\n", 3, "expected point number 1, found 2");
  expectError("4 2 0 0\n0 0 0\n1 1 0\n", 1, "the header says 4 points but the file ends after 2");
  expectError(points + "3 0\n0 0 1\n1 1 3\n", 7,
              "segment endpoint 3 is not a point number (the points are numbered 0 to 2)");
  expectError(points + "3 0\n0 0 1\n1 2 2\n", 7, "the segment joins point 2 to itself");
  // The header announces more segments than there are: the hole header is
  // taken for the third and does not fit.
  expectError(points + "3 0\n0 0 1\n1 1 2\n0\n", 8,
              "expected 3 fields, found 1 (this would be segment 3 of the 3 that line 5 announces)");
  expectError(points + segments, 8, "the file ends after the segments; expected the header '<#holes>'");
  expectError(points + segments + "1\n0 inf 0\n", 10, "'inf' is not a finite number");
  expectError(points + segments + "0\n1\n0 1 1 1\n5\n", 12, "unexpected line after the regions");
  expectError("# only a comment\n", 1, "the file ends before any point");
  const std::string empty = errorOf("");
  EXPECT_NE(empty.find("bad.poly: the file ends before any point"), std::string::npos) << empty;
}

} // namespace
} // namespace vdt
