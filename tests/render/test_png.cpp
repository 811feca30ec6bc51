#include "core/base/errors.h"
#include "render/draw/picture2.h"
#include "render/gl/image.h"
#include "render_test_util.h"

#include <stb/stb_image.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <set>

#include <unistd.h>

namespace fs = std::filesystem;
using namespace vdt::render;

namespace {

class Png : public ::testing::Test {
protected:
  void SetUp() override {
    static int counter = 0;
    dir_ = fs::temp_directory_path() /
           ("vdt_test_png_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::set<std::string> listing() const {
    std::set<std::string> names;
    for (const auto& e : fs::directory_iterator(dir_))
      names.insert(e.path().filename().string());
    return names;
  }
  fs::path dir_;
};

Image pattern(int w, int h) {
  Image image(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const std::size_t i =
          (static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x)) * 4;
      image.rgba[i] = static_cast<std::uint8_t>(x * 7);
      image.rgba[i + 1] = static_cast<std::uint8_t>(y * 13);
      image.rgba[i + 2] = static_cast<std::uint8_t>((x + y) * 3);
      image.rgba[i + 3] = static_cast<std::uint8_t>(x == 0 ? 128 : 255);
    }
  return image;
}

Image load(const std::string& path) {
  int w = 0, h = 0, n = 0;
  unsigned char* data = stbi_load(path.c_str(), &w, &h, &n, 4);
  if (!data)
    return {};
  Image image(w, h);
  std::copy(data, data + image.rgba.size(), image.rgba.begin());
  stbi_image_free(data);
  return image;
}

} // namespace

TEST_F(Png, WritesAFileThatReadsBackTheSame) {
  const Image image = pattern(37, 21); // odd sizes: no row padding assumed
  const std::string path = (dir_ / "p.png").string();
  writePng(image, path);
  const Image back = load(path);
  EXPECT_EQ(back.width, 37);
  EXPECT_EQ(back.height, 21);
  EXPECT_EQ(back.rgba, image.rgba);
  EXPECT_EQ(listing(), std::set<std::string>{"p.png"}); // no temporary left

  writePng(pattern(5, 5), path); // replaces
  EXPECT_EQ(load(path).width, 5);
}

TEST_F(Png, RenderedPictureRoundTripsWithTopRowFirst) {
  const auto s = vdt::render::testing::twoTriangles();
  Style2 style;
  style.background = {1.0f, 0.0f, 0.0f, 1.0f};
  const std::string path = (dir_ / "mesh.png").string();
  writePicture2(s, style, 320, 200, path);
  const Image back = load(path);
  ASSERT_EQ(back.width, 320);
  ASSERT_EQ(back.height, 200);
  EXPECT_EQ(back.rgba, renderPicture2(s, style, 320, 200).rgba);
  // The title is at the top of the file (rows top-down): dark text pixels in the top rows.
  int dark = 0;
  for (int y = 0; y < 40; ++y)
    for (int x = 0; x < 200; ++x)
      dark += back.pixel(x, y)[1] < 100 && back.pixel(x, y)[0] < 100 ? 1 : 0;
  EXPECT_GT(dark, 30);
}

TEST_F(Png, FailedWriteThrowsAndLeavesNoTemporary) {
  const Image image = pattern(4, 4);
  EXPECT_THROW(writePng(image, (dir_ / "missing" / "p.png").string()), vdt::InputError);
  EXPECT_TRUE(listing().empty());
  // A directory where the file should go: the rename fails, the temporary goes.
  fs::create_directories(dir_ / "taken.png");
  EXPECT_THROW(writePng(image, (dir_ / "taken.png").string()), vdt::InputError);
  EXPECT_EQ(listing(), std::set<std::string>{"taken.png"});
  EXPECT_TRUE(fs::is_empty(dir_ / "taken.png"));
  // An image without pixels is refused before anything is written.
  EXPECT_THROW(writePng(Image{}, (dir_ / "empty.png").string()), std::invalid_argument);
  EXPECT_EQ(listing(), std::set<std::string>{"taken.png"});
}
