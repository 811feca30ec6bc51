#include "render/view/color_map.h"

#include <algorithm>
#include <cmath>

namespace vdt::render {
namespace {

float toLinear(float c) {
  return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}
float toSrgb(float c) {
  c = std::clamp(c, 0.0f, 1.0f);
  return c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
}

glm::vec3 hex(std::uint32_t rgb) {
  return {static_cast<float>((rgb >> 16) & 0xff) / 255.0f, static_cast<float>((rgb >> 8) & 0xff) / 255.0f,
          static_cast<float>(rgb & 0xff) / 255.0f};
}

std::uint8_t to8(float c) {
  return static_cast<std::uint8_t>(std::lround(std::clamp(c, 0.0f, 1.0f) * 255.0f));
}

} // namespace

glm::vec3 srgbToLinear(const glm::vec3& s) {
  return {toLinear(s.r), toLinear(s.g), toLinear(s.b)};
}
glm::vec3 linearToSrgb(const glm::vec3& l) {
  return {toSrgb(l.r), toSrgb(l.g), toSrgb(l.b)};
}

// Björn Ottosson's Oklab (2020).
glm::vec3 linearToOklab(const glm::vec3& c) {
  const float l = std::cbrt(0.4122214708f * c.r + 0.5363325363f * c.g + 0.0514459929f * c.b);
  const float m = std::cbrt(0.2119034982f * c.r + 0.6806995451f * c.g + 0.1073969566f * c.b);
  const float s = std::cbrt(0.0883024619f * c.r + 0.2817188376f * c.g + 0.6299787005f * c.b);
  return {0.2104542553f * l + 0.7936177850f * m - 0.0040720468f * s,
          1.9779984951f * l - 2.4285922050f * m + 0.4505937099f * s,
          0.0259040371f * l + 0.7827717662f * m - 0.8086757660f * s};
}

glm::vec3 oklabToLinear(const glm::vec3& lab) {
  const float l = lab.x + 0.3963377774f * lab.y + 0.2158037573f * lab.z;
  const float m = lab.x - 0.1055613458f * lab.y - 0.0638541728f * lab.z;
  const float s = lab.x - 0.0894841775f * lab.y - 1.2914855480f * lab.z;
  const float l3 = l * l * l, m3 = m * m * m, s3 = s * s * s;
  return {4.0767416621f * l3 - 3.3077115913f * m3 + 0.2309699292f * s3,
          -1.2684380046f * l3 + 2.6097574011f * m3 - 0.3413193965f * s3,
          -0.0041960863f * l3 - 0.7034186147f * m3 + 1.7076147010f * s3};
}

ColorMap ColorMap::viridis() {
  struct Published {
    float t;
    std::uint32_t rgb;
  };
  static constexpr Published kViridis[] = {
      {0.0f / 9.0f, 0x440154}, {1.0f / 9.0f, 0x482878}, {2.0f / 9.0f, 0x3E4A89}, {0.25f, 0x3B528B},
      {3.0f / 9.0f, 0x31688E}, {4.0f / 9.0f, 0x26828E}, {0.5f, 0x21908C},        {5.0f / 9.0f, 0x1F9E89},
      {6.0f / 9.0f, 0x35B779}, {0.75f, 0x5DC863},       {7.0f / 9.0f, 0x6DCD59}, {8.0f / 9.0f, 0xB4DE2C},
      {9.0f / 9.0f, 0xFDE725}};
  ColorMap map;
  for (const auto& p : kViridis)
    map.keys_.push_back({p.t, linearToOklab(srgbToLinear(hex(p.rgb)))});
  return map;
}

glm::vec3 ColorMap::color(float t) const {
  t = std::isnan(t) ? 0.0f : std::clamp(t, 0.0f, 1.0f);
  auto hi = std::upper_bound(keys_.begin(), keys_.end(), t, [](float v, const Key& k) { return v < k.t; });
  if (hi == keys_.begin())
    return linearToSrgb(oklabToLinear(keys_.front().lab));
  if (hi == keys_.end())
    return linearToSrgb(oklabToLinear(keys_.back().lab));
  const auto lo = hi - 1;
  const float u = (t - lo->t) / (hi->t - lo->t);
  return linearToSrgb(oklabToLinear(lo->lab + (hi->lab - lo->lab) * u));
}

std::array<std::uint8_t, 3> ColorMap::color8(float t) const {
  const glm::vec3 c = color(t);
  return {to8(c.r), to8(c.g), to8(c.b)};
}

std::vector<std::uint8_t> ColorMap::table(int n) const {
  n = std::max(n, 2);
  std::vector<std::uint8_t> rgba;
  rgba.reserve(static_cast<std::size_t>(n) * 4);
  for (int i = 0; i < n; ++i) {
    const auto c = color8(static_cast<float>(i) / static_cast<float>(n - 1));
    rgba.insert(rgba.end(), {c[0], c[1], c[2], 255});
  }
  return rgba;
}

} // namespace vdt::render
