#pragma once
// Colour maps for per-triangle quantities. Viridis (van der Walt and Smith,
// matplotlib 1.5): perceptually uniform, lightness increasing from dark
// purple to yellow, readable by colour-blind viewers and in greyscale.
#include <glm/vec3.hpp>

#include <array>
#include <cstdint>
#include <vector>

namespace vdt::render {

class ColorMap {
public:
  // Built from 13 of viridis' published colours (the ten of viridis(10), at
  // t = k/9, and those at 1/4, 1/2, 3/4), interpolated linearly in Oklab,
  // where straight lines are perceptually even; the colours differ from the
  // 256-entry original by at most about one level.
  static ColorMap viridis();

  // sRGB-encoded colour in [0, 1]^3 for t in [0, 1] (clamped; NaN gives t = 0).
  glm::vec3 color(float t) const;
  // The same as 8-bit sRGB.
  std::array<std::uint8_t, 3> color8(float t) const;
  // n >= 2 colours at t = i / (n - 1), RGBA8 (alpha 255): the GPU's lookup table.
  std::vector<std::uint8_t> table(int n) const;

private:
  struct Key {
    float t;
    glm::vec3 lab; // Oklab
  };
  std::vector<Key> keys_;
};

// Conversions used by the colour map, exposed for tests.
glm::vec3 srgbToLinear(const glm::vec3& srgb);
glm::vec3 linearToSrgb(const glm::vec3& linear);
glm::vec3 linearToOklab(const glm::vec3& linear);
glm::vec3 oklabToLinear(const glm::vec3& lab);

} // namespace vdt::render
