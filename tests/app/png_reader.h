#pragma once
// Reading a PNG the window wrote, for the window tests' pixel checks: stb_image
// compiled into each test file that includes this (static, so each has its
// own copy and none clashes), and the picture as RGB.
#define STB_IMAGE_IMPLEMENTATION
#define STB_IMAGE_STATIC
#include <stb/stb_image.h>

#include <array>
#include <cstddef>
#include <string>

namespace {

struct Png {
  int w = 0, h = 0;
  unsigned char* px = nullptr;
  explicit Png(const std::string& path) {
    int n = 0;
    px = stbi_load(path.c_str(), &w, &h, &n, 3);
  }
  ~Png() { stbi_image_free(px); }
  Png(const Png&) = delete;
  Png& operator=(const Png&) = delete;
  std::array<int, 3> at(int x, int y) const {
    const unsigned char* p = px + 3 * (std::size_t(y) * std::size_t(w) + std::size_t(x));
    return {p[0], p[1], p[2]};
  }
};

} // namespace
