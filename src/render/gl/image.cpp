#include "render/gl/image.h"

#include "core/base/atomic_file.h"
#include "core/base/errors.h"
#include "render/gl/gl_loader.h"

#include <stb_image_write.h>

#include <algorithm>
#include <cstring>
#include <stdexcept>

namespace vdt::render {

Image readPixels(int width, int height) {
  if (width <= 0 || height <= 0)
    throw std::invalid_argument("readPixels: size " + std::to_string(width) + "x" + std::to_string(height) +
                                " is not positive");
  Image image(width, height);
  const std::size_t row = static_cast<std::size_t>(width) * 4;
  std::vector<std::uint8_t> bottomUp(image.rgba.size());
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, bottomUp.data());
  checkGl("readPixels");
  for (int y = 0; y < height; ++y)
    std::memcpy(image.rgba.data() + static_cast<std::size_t>(y) * row,
                bottomUp.data() + static_cast<std::size_t>(height - 1 - y) * row, row);
  return image;
}

void writePng(const Image& image, const std::string& path) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgba.size() != static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) * 4)
    throw std::invalid_argument("writePng: the image has no pixels or the wrong number of them");
  // Encoded in memory and written by writeTextAtomically, which checks every
  // write and the close: stbi_write_png's own fwrite calls go unchecked, so
  // a full disk or a file size limit left a PNG cut mid-IDAT.
  std::string png;
  const auto append = [](void* context, void* data, int size) {
    static_cast<std::string*>(context)->append(static_cast<const char*>(data),
                                               static_cast<std::size_t>(size));
  };
  if (stbi_write_png_to_func(append, &png, image.width, image.height, 4, image.rgba.data(),
                             image.width * 4) == 0)
    throw InputError("cannot write " + path + ": the PNG encoder failed");
  writeTextAtomically(path, png);
}

} // namespace vdt::render
