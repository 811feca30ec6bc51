#include "render/view/color_map.h"
#include "render/view/ticks.h"
#include "render_test_util.h"

#include <gtest/gtest.h>

using namespace vdt::render;
using namespace vdt::render::testing;

TEST(ColorMap, ViridisEndpointsAndPublishedColours) {
  const ColorMap map = ColorMap::viridis();
  EXPECT_LE(maxDifference(rgb(map.color8(0.0f)), {0x44, 0x01, 0x54}), 1);
  EXPECT_LE(maxDifference(rgb(map.color8(1.0f)), {0xFD, 0xE7, 0x25}), 1);
  EXPECT_LE(maxDifference(rgb(map.color8(0.5f)), {0x21, 0x90, 0x8C}), 1);
  // Outside [0, 1] and NaN clamp to the ends.
  EXPECT_EQ(map.color8(-3.0f), map.color8(0.0f));
  EXPECT_EQ(map.color8(7.0f), map.color8(1.0f));
  EXPECT_EQ(map.color8(std::nanf("")), map.color8(0.0f));
}

TEST(ColorMap, LightnessIncreasesMonotonically) {
  const ColorMap map = ColorMap::viridis();
  double previousY = -1.0, previousL = -1.0;
  for (int i = 0; i <= 1000; ++i) {
    const float t = static_cast<float>(i) / 1000.0f;
    const glm::vec3 c = map.color(t);
    const glm::vec3 linear = srgbToLinear(c);
    const double Y = 0.2126 * linear.r + 0.7152 * linear.g + 0.0722 * linear.b; // CIE L* is monotone in Y
    const double L = linearToOklab(linear).x;
    EXPECT_GT(L, previousL) << "t = " << t;
    EXPECT_GT(Y, previousY) << "t = " << t;
    previousY = Y;
    previousL = L;
  }
}

TEST(ColorMap, NeighbouringColoursAreClose) {
  // A smooth map: no step between t and t + 1/255 above a few levels.
  const ColorMap map = ColorMap::viridis();
  for (int i = 0; i < 255; ++i)
    EXPECT_LE(maxDifference(rgb(map.color8(static_cast<float>(i) / 255.0f)),
                            rgb(map.color8(static_cast<float>(i + 1) / 255.0f))),
              4)
        << i;
}

TEST(ColorMap, TableSamplesTheMap) {
  const ColorMap map = ColorMap::viridis();
  const auto table = map.table(256);
  ASSERT_EQ(table.size(), 256u * 4u);
  for (int i : {0, 100, 255}) {
    const auto c = map.color8(static_cast<float>(i) / 255.0f);
    EXPECT_EQ(table[static_cast<std::size_t>(4 * i)], c[0]);
    EXPECT_EQ(table[static_cast<std::size_t>(4 * i + 3)], 255);
  }
}

TEST(ColorMap, OklabRoundTrip) {
  for (glm::vec3 c :
       {glm::vec3(0.1f, 0.5f, 0.9f), glm::vec3(1.0f), glm::vec3(0.0f), glm::vec3(0.27f, 0.0f, 0.33f)}) {
    const glm::vec3 back = linearToSrgb(oklabToLinear(linearToOklab(srgbToLinear(c))));
    EXPECT_NEAR(back.r, c.r, 1e-4f);
    EXPECT_NEAR(back.g, c.g, 1e-4f);
    EXPECT_NEAR(back.b, c.b, 1e-4f);
  }
  EXPECT_NEAR(linearToOklab(glm::vec3(1.0f)).x, 1.0f, 1e-4f); // white has L = 1
}

TEST(Ticks, NiceValuesWithinTheRange) {
  Ticks t = niceTicks(0.8f, 1.0f, 4); // single-precision ends, as Style2 holds them
  ASSERT_EQ(t.values.size(), 5u);
  EXPECT_EQ(formatTick(t.values.front(), t.decimals), "0.80");
  EXPECT_EQ(formatTick(t.values[1], t.decimals), "0.85");
  EXPECT_EQ(formatTick(t.values.back(), t.decimals), "1.00");

  t = niceTicks(0.0, 60.0, 4);
  EXPECT_EQ(t.decimals, 0);
  EXPECT_EQ(t.values, (std::vector<double>{0, 20, 40, 60}));

  t = niceTicks(0.0, 1.0, 5);
  EXPECT_EQ(t.values.size(), 6u);
  EXPECT_EQ(t.decimals, 1);

  t = niceTicks(-0.013, 0.0421, 5);
  for (std::size_t i = 0; i < t.values.size(); ++i) {
    EXPECT_GE(t.values[i], -0.013);
    EXPECT_LE(t.values[i], 0.0421);
    if (i > 0) {
      EXPECT_GT(t.values[i], t.values[i - 1]);
    }
  }
  EXPECT_GE(t.values.size(), 3u);
  EXPECT_EQ(formatTick(-0.0001, 2), "0.00"); // never "-0.00"
  EXPECT_EQ(niceTicks(0.5, 0.5).values.size(), 1u);
  EXPECT_TRUE(niceTicks(0.0, std::nan("")).values.empty());
}
