#include "core/base/errors.h"
#include "core/io/point_io.h"

#include "temp_dir_test.h"

#include <gtest/gtest.h>

#include <charconv>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include <unistd.h>

namespace fs = std::filesystem;
using vdt::InputError;
using vdt::readPoints;

namespace {

class PointIo : public vdt::testing::TempDirTest {
protected:
  // The message of the InputError that reading `content` as `name` throws.
  std::string errorOf(const std::string& name, const std::string& content) {
    const std::string path = write(name, content);
    try {
      readPoints(path);
    } catch (const InputError& e) {
      return e.what();
    }
    ADD_FAILURE() << "no InputError for " << name << ":\n" << content;
    return {};
  }
};

// Asserts that `message` starts at the given file and line and says `what`.
void expectError(const std::string& message, const std::string& fileLine, const std::string& what) {
  EXPECT_NE(message.find(fileLine), std::string::npos) << message;
  EXPECT_NE(message.find(what), std::string::npos) << message;
}

TEST_F(PointIo, XyzAcceptsSpacesTabsCommasInAnyMix) {
  auto ps = readPoints(write("a.xyz", "1 2\n3\t4\n5,6\n7, 8\n9 ,10\n  11\t,\t12  \n13 ,\t 14\n"));
  ASSERT_EQ(ps.points.size(), 7u);
  EXPECT_EQ(ps.dim, 2);
  for (std::size_t i = 0; i < 7; ++i) {
    EXPECT_EQ(ps.points[i].x, static_cast<double>(2 * i + 1));
    EXPECT_EQ(ps.points[i].y, static_cast<double>(2 * i + 2));
    EXPECT_EQ(ps.points[i].z, 0.0);
  }
  auto ps3 = readPoints(write("b.xyz", "1\t2,3\n4, 5 6\n"));
  ASSERT_EQ(ps3.points.size(), 2u);
  EXPECT_EQ(ps3.dim, 3);
  EXPECT_EQ(ps3.points[0], glm::dvec3(1, 2, 3));
  EXPECT_EQ(ps3.points[1], glm::dvec3(4, 5, 6));
}

TEST_F(PointIo, CommentsBlankLinesCrlfAndNumberForms) {
  auto ps = readPoints(write("c.txt", "# x y z\n\n1 2 3 # trailing comment\n   \n\t# indented comment\r\n"
                                      "-1.5e-3 +2 .25\r\n4. -0 1E2\n#\n"));
  ASSERT_EQ(ps.points.size(), 3u);
  EXPECT_EQ(ps.dim, 3);
  EXPECT_EQ(ps.points[0], glm::dvec3(1, 2, 3));
  EXPECT_EQ(ps.points[1], glm::dvec3(-1.5e-3, 2, 0.25));
  EXPECT_EQ(ps.points[2], glm::dvec3(4, 0, 100));
}

TEST_F(PointIo, ByteOrderMarkAndUppercaseExtension) {
  auto ps = readPoints(write("d.XYZ", "\xEF\xBB\xBF"
                                      "1 2\n3 4"));
  ASSERT_EQ(ps.points.size(), 2u); // and the last line needs no newline
  EXPECT_EQ(ps.points[1], glm::dvec3(3, 4, 0));
}

TEST_F(PointIo, DimIsTwoWhenEveryZIsZero) {
  EXPECT_EQ(readPoints(write("z0.xyz", "1 2 0\n3 4 0.0\n5 6 -0\n")).dim, 2);
  EXPECT_EQ(readPoints(write("z1.xyz", "1 2 0\n3 4 1e-300\n5 6 0\n")).dim, 3);
  EXPECT_EQ(readPoints(write("z2.xyz", "1 2\n3 4\n")).dim, 2);
}

TEST_F(PointIo, DuplicatesAreKeptInFileOrder) {
  auto ps = readPoints(write("dup.xyz", "1 1\n0 0\n1 1\n"));
  ASSERT_EQ(ps.points.size(), 3u);
  EXPECT_EQ(ps.points[0], ps.points[2]);
  EXPECT_EQ(ps.points[1], glm::dvec3(0, 0, 0));
}

TEST_F(PointIo, Node2dWithAttributesAndMarkersZeroBased) {
  auto ps = readPoints(write("a.node", "# Triangle output\n4 2 1 1\n0 0 0 7.5 1\n1 1 0 7.5 0\n"
                                       "2 1 1 -3 2 # marker 2\n3 0 1 0 -1\n# end\n"));
  ASSERT_EQ(ps.points.size(), 4u);
  EXPECT_EQ(ps.dim, 2);
  EXPECT_EQ(ps.points[2], glm::dvec3(1, 1, 0));
  EXPECT_EQ(ps.points[3], glm::dvec3(0, 1, 0));
}

TEST_F(PointIo, Node3dWithoutMarkersOneBased) {
  auto ps = readPoints(write("b.node", "3 3 0 0\n1 0 0 0\n2 1 0 0.5\n3 0 1 2\n"));
  ASSERT_EQ(ps.points.size(), 3u);
  EXPECT_EQ(ps.dim, 3);
  EXPECT_EQ(ps.points[1], glm::dvec3(1, 0, 0.5));
}

TEST_F(PointIo, NodeWithFlatZIsTwoDimensionalAndShortHeaderUsesTetgenDefaults) {
  auto ps = readPoints(write("c.node", "2\n1 0 0 0\n2 1 0 0\n")); // TetGen: dim 3, no attributes/markers
  ASSERT_EQ(ps.points.size(), 2u);
  EXPECT_EQ(ps.dim, 2);
}

TEST_F(PointIo, NotANumber) {
  expectError(errorOf("pts.xyz", "1 2\n3 4\n5 abc\n"), "pts.xyz:3:", "'abc' is not a number");
  expectError(errorOf("pts.xyz", "1 2\n# c\n\n1.5x 2\n"), "pts.xyz:4:", "'1.5x' is not a number");
  expectError(errorOf("pts.xyz", "1 2\n1 0x10\n"), "pts.xyz:2:", "'0x10' is not a number");
  expectError(errorOf("pts.xyz", "1 2\n1 +-2\n"), "pts.xyz:2:", "'+-2' is not a number");
  expectError(errorOf("pts.xyz", "1 2\n1 1e400\n"), "pts.xyz:2:", "out of the range");
}

TEST_F(PointIo, HeaderRowGetsAHint) {
  expectError(errorOf("pts.txt", "x,y,z\n1,2,3\n"), "pts.txt:1:", "comment out a header line");
}

TEST_F(PointIo, NonFiniteNumbers) {
  expectError(errorOf("pts.xyz", "1 2\nnan 4\n"), "pts.xyz:2:", "'nan' is not a finite number");
  expectError(errorOf("pts.xyz", "1 2\n3 4\n5 -inf\n"), "pts.xyz:3:", "'-inf' is not a finite number");
  expectError(errorOf("pts.xyz", "1 2\n3 4\n5 Infinity\n"), "pts.xyz:3:", "not a finite number");
}

TEST_F(PointIo, WrongFieldCounts) {
  expectError(errorOf("pts.xyz", "1 2\n3 4\n5 6 7 8\n"), "pts.xyz:3:", "expected 2 or 3 numbers, found 4");
  expectError(errorOf("pts.xyz", "1 2\n3\n"), "pts.xyz:2:", "expected 2 or 3 numbers, found 1");
}

TEST_F(PointIo, MixedDimensions) {
  expectError(errorOf("pts.xyz", "# 2D\n1 2\n3 4\n5 6 7\n"),
              "pts.xyz:4:", "this line has 3 numbers but line 2 has 2");
  expectError(errorOf("pts.xyz", "1 2 3\n3 4\n"), "pts.xyz:2:", "line 1 has 3");
}

TEST_F(PointIo, EmptyFields) {
  expectError(errorOf("pts.xyz", "1 2\n1,,2\n"), "pts.xyz:2:", "between two commas");
  expectError(errorOf("pts.xyz", "1 2\n1 2\n1,2,\n"), "pts.xyz:3:", "ends with ','");
  expectError(errorOf("pts.xyz", ",1,2\n"), "pts.xyz:1:", "starts with ','");
}

TEST_F(PointIo, EmptyFiles) {
  expectError(errorOf("pts.xyz", ""), "pts.xyz", "no points");
  expectError(errorOf("pts.xyz", "# only\n\n  # comments\n"), "pts.xyz", "no points");
  expectError(errorOf("pts.node", "# nothing\n"), "pts.node", "no points");
  expectError(errorOf("pts.node", "0 2 0 0\n"), "pts.node:1:", "no points");
}

TEST_F(PointIo, NodeBodyShorterThanHeader) {
  expectError(errorOf("pts.node", "# c\n4 2 0 0\n0 0 0\n1 1 0\n2 1 1\n"),
              "pts.node:2:", "the header says 4 points but the file has only 3");
}

TEST_F(PointIo, NodeBodyLongerThanHeader) {
  expectError(errorOf("pts.node", "2 2 0 0\n0 0 0\n1 1 0\n2 1 1\n"), "pts.node:4:", "unexpected line");
}

TEST_F(PointIo, NodeFieldCountIndexAndHeaderErrors) {
  expectError(errorOf("pts.node", "3 2 1 1\n0 0 0 5 1\n1 1 0 5\n"), "pts.node:3:",
              "expected 5 fields (index, 2 coordinates, 1 attributes, 1 boundary markers), found 4");
  expectError(errorOf("pts.node", "3 2 0 0\n1 0 0\n2 1 0\n4 1 1\n"),
              "pts.node:4:", "expected point index 3, found 4");
  expectError(errorOf("pts.node", "2 2 0 0\n5 0 0\n6 1 0\n"),
              "pts.node:2:", "the first point index must be 0 or 1, found 5");
  expectError(errorOf("pts.node", "2 4 0 0\n"), "pts.node:1:", "the dimension must be 2 or 3, found 4");
  expectError(errorOf("pts.node", "2 2 0 2\n"), "pts.node:1:", "boundary markers must be 0 or 1");
  expectError(errorOf("pts.node", "2.5 2 0 0\n"), "pts.node:1:", "whole number");
  expectError(errorOf("pts.node", "-2 2 0 0\n"), "pts.node:1:", "whole number");
  expectError(errorOf("pts.node", "1 2 0 0 9\n"), "pts.node:1:", "found 5 fields");
  expectError(errorOf("pts.node", "2 2 0 1\n0 0 0 1\n1 1 nan 0\n"), "pts.node:3:", "not a finite number");
  expectError(errorOf("pts.node", "2 2 0 1\n0 0 0 1\n1 1 0 x\n"), "pts.node:3:", "boundary marker");
  expectError(errorOf("pts.node", "2 2 1 0\n0 0 0 a\n1 1 0 1\n"), "pts.node:2:", "'a' is not a number");
}

TEST_F(PointIo, MissingFileDirectoryAndUnknownExtension) {
  const std::string missing = (dir_ / "missing.xyz").string();
  try {
    readPoints(missing);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "cannot open " + missing + ": No such file or directory");
  }
  fs::create_directory(dir_ / "folder.xyz");
  try {
    readPoints((dir_ / "folder.xyz").string());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("folder.xyz"), std::string::npos) << e.what();
  }
  const std::string msg = errorOf("pts.csv", "1,2\n");
  expectError(msg, "pts.csv", ".xyz");
  EXPECT_NE(msg.find(".txt"), std::string::npos) << msg;
  EXPECT_NE(msg.find(".node"), std::string::npos) << msg;
}

TEST_F(PointIo, HundredThousandPointsRoundTripExactly) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  std::vector<glm::dvec3> points(100000);
  std::string text = "# random points\n";
  const char* seps[] = {" ", "\t", ",", ", "};
  char buf[64];
  for (std::size_t i = 0; i < points.size(); ++i) {
    points[i] = {uni(rng) * 1e3, uni(rng) * 1e-5, uni(rng)};
    for (int k = 0; k < 3; ++k) {
      auto r = std::to_chars(buf, buf + sizeof buf, points[i][k]);
      text.append(buf, r.ptr);
      text += k < 2 ? seps[(i + static_cast<std::size_t>(k)) % 4] : "\n";
    }
  }
  auto ps = readPoints(write("big.xyz", text));
  EXPECT_EQ(ps.dim, 3);
  ASSERT_EQ(ps.points.size(), points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
    ASSERT_EQ(ps.points[i], points[i]) << "point " << i;
}

} // namespace
