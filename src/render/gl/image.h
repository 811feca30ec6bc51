#pragma once
// RGBA8 pictures: reading back what GL drew, and writing PNG files.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace vdt::render {

struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba; // rows from the top, 4 bytes per pixel, sRGB

  Image() = default;
  Image(int w, int h)
      : width(w), height(h), rgba(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4) {}
  // Pixel (x, y), y from the top; (x, y) must be inside.
  std::array<std::uint8_t, 4> pixel(int x, int y) const {
    const std::size_t i =
        (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)) * 4;
    return {rgba[i], rgba[i + 1], rgba[i + 2], rgba[i + 3]};
  }
};

// Reads (0, 0, width, height) of the current read framebuffer (glReadPixels,
// whose rows start at the bottom) into an Image whose rows start at the top.
// Read a window's back buffer before swapping it.
Image readPixels(int width, int height);

// Writes a PNG through a temporary file renamed over `path` (core's
// writeAtomically): a failure leaves neither a partial file nor a
// temporary one, and throws vdt::InputError "cannot write PATH: REASON".
void writePng(const Image& image, const std::string& path);

} // namespace vdt::render
