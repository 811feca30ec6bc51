#pragma once
// An OpenGL 3.3 core context without a display, through OSMesa (software,
// llvmpipe): for tests and for pictures written from the command line. Its
// default framebuffer is a width x height RGBA8 buffer with a 24-bit depth
// buffer in main memory.
#include <memory>
#include <string>

namespace vdt::render {

class OffscreenContext {
public:
  // Creates the context, makes it current and loads GL. Throws
  // std::runtime_error saying what failed (bad size, no OSMesa context of
  // the needed kind, GL loading).
  OffscreenContext(int width, int height);
  ~OffscreenContext();
  OffscreenContext(const OffscreenContext&) = delete;
  OffscreenContext& operator=(const OffscreenContext&) = delete;

  // Makes this context current on the calling thread and reloads GL (glad's
  // function table is global; another provider may have replaced it).
  void makeCurrent();

  int width() const;
  int height() const;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

} // namespace vdt::render
