// What the 2D and 3D mesh writers share (mesh_write.h, text_write.h): the
// format from the extension in any case, one wording for an unknown one and
// for a coordinate that is not finite, and numbers that read back exactly.
#include "core/base/errors.h"
#include "core/io/mesh_write.h"
#include "core/io/text_write.h"

#include <glm/vec3.hpp>
#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <limits>
#include <random>
#include <string>

namespace vdt {
namespace {

enum class Kind { A, B };
constexpr std::pair<std::string_view, Kind> kKinds[] = {{".aa", Kind::A}, {".b", Kind::B}};

std::string messageOf(const auto& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(MeshWrite, FormatFollowsTheExtensionInAnyCase) {
  EXPECT_EQ(writeFormatOf<Kind>("dir/x.aa", "thing", kKinds), Kind::A);
  EXPECT_EQ(writeFormatOf<Kind>("x.B", "thing", kKinds), Kind::B);
  EXPECT_EQ(messageOf([] { writeFormatOf<Kind>("out/x.c", "odd thing", kKinds); }),
            "cannot write out/x.c: unknown odd thing file extension (accepted: .aa, .b)");
  EXPECT_EQ(messageOf([] { writeFormatOf<Kind>("noextension", "thing", kKinds); }),
            "cannot write noextension: unknown thing file extension (accepted: .aa, .b)");
}

TEST(MeshWrite, EveryCoordinateMustBeFinite) {
  EXPECT_NO_THROW(requireFiniteVertex("m.off", 0, glm::dvec3(1.0, -2.0, 0.0)));
  for (int k = 0; k < 3; ++k) {
    glm::dvec3 p(0.0);
    p[k] = k == 1 ? std::numeric_limits<double>::quiet_NaN() : std::numeric_limits<double>::infinity();
    EXPECT_EQ(messageOf([&] { requireFiniteVertex("m.off", 7, p); }),
              "cannot write m.off: vertex 7 has a coordinate that is not a finite number")
        << "coordinate " << k;
  }
}

TEST(TextWrite, NumbersReadBackExactlyInTheShortestForm) {
  std::string out;
  text::appendNumber(out, 0.1);
  out += ' ';
  text::appendNumber(out, -2.0);
  out += ' ';
  text::appendInteger(out, -9007199254740993LL);
  EXPECT_EQ(out, "0.1 -2 -9007199254740993");
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1e6, 1e6);
  for (int i = 0; i < 1000; ++i) {
    const double v = u(rng) * std::pow(10.0, static_cast<double>(i % 40 - 20));
    std::string s;
    text::appendNumber(s, v);
    double back = 0.0;
    std::from_chars(s.data(), s.data() + s.size(), back);
    ASSERT_EQ(back, v) << s;
  }
}

} // namespace
} // namespace vdt
