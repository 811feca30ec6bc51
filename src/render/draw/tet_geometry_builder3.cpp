#include "render/draw/tet_geometry_builder3.h"

#include <type_traits>
#include <utility>

namespace vdt::render {

// It owns GL objects (or a thread): never copied.
static_assert(!std::is_copy_constructible_v<TetGeometryBuilder3> &&
              !std::is_copy_assignable_v<TetGeometryBuilder3>);

TetGeometryBuilder3::TetGeometryBuilder3() : thread_([this] { run(); }) {}

TetGeometryBuilder3::~TetGeometryBuilder3() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
    waiting_.reset();
  }
  changed_.notify_all();
  thread_.join();
}

void TetGeometryBuilder3::request(TetGeometryInput input) {
  {
    std::lock_guard lock(mutex_);
    waiting_ = std::move(input);
  }
  changed_.notify_all();
}

std::optional<TetGeometry3> TetGeometryBuilder3::take() {
  std::lock_guard lock(mutex_);
  if (error_)
    std::rethrow_exception(std::exchange(error_, nullptr));
  return std::exchange(done_, std::nullopt);
}

void TetGeometryBuilder3::wait() {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [&] { return !waiting_ && !building_; });
}

bool TetGeometryBuilder3::pending() const {
  std::lock_guard lock(mutex_);
  return waiting_.has_value() || building_ || done_.has_value() || error_;
}

void TetGeometryBuilder3::run() {
  std::unique_lock lock(mutex_);
  for (;;) {
    changed_.wait(lock, [&] { return stop_ || waiting_; });
    if (stop_)
      return;
    std::optional<TetGeometry3> built;
    std::exception_ptr error;
    {
      // Its shared data is let go unlocked: freeing a mesh takes time.
      const TetGeometryInput input = std::move(*waiting_);
      waiting_.reset();
      building_ = true;
      lock.unlock();
      try {
        static const std::vector<double> none;
        built = buildTetGeometry(*input.mesh, input.values ? *input.values : none, *input.neighbours,
                                 input.options, input.bounds);
      } catch (...) {
        error = std::current_exception();
      }
    }
    lock.lock();
    building_ = false;
    if (error)
      error_ = error;
    else
      done_ = std::move(built);
    changed_.notify_all();
  }
}

} // namespace vdt::render
