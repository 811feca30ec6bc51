#pragma once
// The window's timeline: every state of a run (iteration 0, each iteration,
// each thesis vertex step and each drag) kept within a memory budget, so
// that any past state can be shown again and the run resumed from it.
//
// A state is its positions (one array per state, shared with the state
// before when nothing moved) and its connectivity as a flat array of words
// (connectivityArrays), stored as the words that differ from a key state's
// array: a flip rewires a few words, so most states cost little more than
// their positions. A state whose differences grow past a third of the key's
// becomes the next key. Restoring a state writes its key, its differences
// and its positions into a copy of the scene's iteration-0 mesh (which keeps
// every property the arrays do not carry): exactly the state the run was
// in, which the worker's snapshot builder and optimiser take as they take a
// scene.
//
// When the states outgrow the budget, the timeline thins them: vertex-step
// and drag states first (keeping the newest), then every other state;
// iteration 0, the newest state and the one on screen are always kept. What
// the states cost is reported, so the window can say what the budget holds.
//
// Mesh is Mesh2 or TetComplex, with meshPositions, setMeshPositions,
// connectivityArrays and setConnectivityArrays (core/tri/mesh2_state.h,
// core/tet/mesh3_state.h); Record has recordBytes (iteration_record.h).
// Used by the worker thread only.
#include "optim/scheme/iteration_record.h"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

namespace vdt {

// What the window shows of a frame: enough to label the slider.
struct TimelineMark {
  std::uint64_t id = 0;         // stable across thinning, increasing along the run
  int iteration = 0;            // whole iterations done
  std::size_t verticesDone = 0; // thesis vertex steps into the next iteration (0: a whole iteration)
  bool drag = false;            // a vertex moved by hand
  double energy = 0.0;
};

// The timeline as the UI sees it, copied under the worker's mutex.
struct TimelineInfo {
  std::vector<TimelineMark> frames; // oldest first
  std::size_t bytes = 0;            // held now
  std::size_t budget = 0;
  std::size_t thinned = 0; // frames dropped to stay within the budget since the scene started
  // Of the newest frame: its positions, connectivity differences (or key)
  // and records.
  std::size_t lastFrameBytes = 0;
  std::size_t keyBytes = 0; // the newest key's connectivity array
  std::size_t keys = 0;     // key states among the frames
};

inline constexpr std::size_t kDefaultTimelineBudget = std::size_t(512) << 20; // 512 MiB

template <class Mesh, class Vec, class Record, class Step, class SchemeState, class Options> class Timeline {
public:
  using Words = std::vector<std::uint32_t>;
  using Delta = std::vector<std::pair<std::uint32_t, std::uint32_t>>; // (index, word)

  struct Frame {
    TimelineMark mark;
    std::shared_ptr<const std::vector<Vec>> positions;
    std::shared_ptr<const Words> key;   // the key state's connectivity
    std::shared_ptr<const Delta> delta; // this state's words that differ from it (null: none)
    Record last;                        // the last whole iteration's record
    Record shown;                       // what the state shows: its iteration's or step's flips
    Step step;                          // the vertex step that made it (vertex kNone: none)
    SchemeState scheme;                 // the optimiser's own state then
    Options options;                    // in force then
    std::size_t bytes = 0;              // its records (not its positions, key or differences)
  };

  explicit Timeline(std::size_t budget = kDefaultTimelineBudget) : budget_(budget) {}

  // A new budget, the frames thinned at once if they pass it (never `keep`).
  void setBudget(std::size_t budget, std::optional<std::uint64_t> keep = std::nullopt) {
    budget_ = budget;
    if (bytes_ > budget_)
      thin(keep);
  }
  std::size_t budget() const { return budget_; }
  void clear() {
    frames_.clear();
    base_.reset();
    bytes_ = 0;
    thinned_ = 0;
    lastFrameBytes_ = 0;
  }
  bool empty() const { return frames_.empty(); }
  std::size_t size() const { return frames_.size(); }
  const Frame& back() const { return frames_.back(); }

  // Appends the state `mesh` is in; `frame` brings everything but the
  // positions and the connectivity. Thins the frames if the budget is passed,
  // never dropping `keep` (the frame on screen). Returns the new frame's id.
  std::uint64_t record(const Mesh& mesh, Frame frame, std::optional<std::uint64_t> keep = std::nullopt) {
    frame.mark.id = nextId_++;
    if (!base_)
      base_ = std::make_shared<const Mesh>(mesh);
    std::size_t added = 0;
    auto positions = std::make_shared<std::vector<Vec>>(meshPositions(mesh));
    if (!frames_.empty() && *frames_.back().positions == *positions) {
      frame.positions = frames_.back().positions; // nothing moved (a refused step, say)
    } else {
      frame.positions = std::move(positions);
      added += frame.positions->size() * sizeof(Vec);
    }
    Words words = connectivityArrays(mesh);
    const Frame* previous = frames_.empty() ? nullptr : &frames_.back();
    Delta delta;
    bool newKey = !previous || previous->key->size() != words.size();
    if (!newKey) {
      const Words& key = *previous->key;
      for (std::size_t i = 0; i < words.size(); ++i)
        if (words[i] != key[i])
          delta.push_back({static_cast<std::uint32_t>(i), words[i]});
      // A difference costs two words: past a third of the key's size, a
      // new key is cheaper for the states to come.
      newKey = delta.size() * sizeof(delta[0]) > key.size() * sizeof(std::uint32_t) / 3;
    }
    if (newKey) {
      frame.key = std::make_shared<const Words>(std::move(words));
      keyBytes_ = frame.key->size() * sizeof(std::uint32_t);
      added += keyBytes_;
    } else {
      frame.key = previous->key;
      const bool same = previous->delta ? *previous->delta == delta : delta.empty();
      if (same) {
        frame.delta = previous->delta;
      } else if (!delta.empty()) {
        frame.delta = std::make_shared<const Delta>(std::move(delta));
        added += frame.delta->size() * sizeof((*frame.delta)[0]);
      }
    }
    frame.bytes = sizeof(Frame) + recordBytes(frame.last) + recordBytes(frame.shown) +
                  recordBytes(frame.step.repair) + recordBytes(frame.scheme.pending);
    added += frame.bytes;
    lastFrameBytes_ = added;
    bytes_ += added;
    frames_.push_back(std::move(frame));
    if (bytes_ > budget_)
      thin(keep);
    return frames_.back().mark.id;
  }

  // The frame with this id, or the nearest earlier one kept (null if none).
  const Frame* find(std::uint64_t id) const {
    auto it = std::upper_bound(frames_.begin(), frames_.end(), id,
                               [](std::uint64_t i, const Frame& f) { return i < f.mark.id; });
    return it == frames_.begin() ? nullptr : &*(it - 1);
  }

  // The state of `frame` as a mesh of its own.
  std::unique_ptr<Mesh> restore(const Frame& frame) const {
    Words words = *frame.key;
    if (frame.delta)
      for (const auto& [i, w] : *frame.delta)
        words[i] = w;
    auto mesh = std::make_unique<Mesh>(*base_);
    setConnectivityArrays(*mesh, words);
    setMeshPositions(*mesh, *frame.positions);
    return mesh;
  }

  // Drops every frame after `id`: the run branches from it.
  void truncateAfter(std::uint64_t id) {
    while (!frames_.empty() && frames_.back().mark.id > id)
      frames_.pop_back();
    recount();
  }

  TimelineInfo info() const {
    TimelineInfo out;
    out.frames.reserve(frames_.size());
    for (const Frame& f : frames_)
      out.frames.push_back(f.mark);
    out.bytes = bytes_;
    out.budget = budget_;
    out.thinned = thinned_;
    out.lastFrameBytes = lastFrameBytes_;
    out.keyBytes = keyBytes_;
    const Words* lastKey = nullptr;
    for (const Frame& f : frames_) {
      out.keys += f.key.get() != lastKey ? 1 : 0;
      lastKey = f.key.get();
    }
    return out;
  }

private:
  bool dropVertexSteps(std::optional<std::uint64_t> keep) {
    const std::size_t before = frames_.size();
    std::vector<Frame> kept;
    kept.reserve(frames_.size());
    for (std::size_t i = 0; i < frames_.size(); ++i) {
      const Frame& f = frames_[i];
      const bool stepFrame = f.mark.verticesDone > 0 || f.mark.drag;
      if (!stepFrame || i == 0 || i + 1 == frames_.size() || (keep && *keep == f.mark.id))
        kept.push_back(f);
    }
    frames_ = std::move(kept);
    thinned_ += before - frames_.size();
    return frames_.size() < before;
  }

  void dropEveryOther(std::optional<std::uint64_t> keep) {
    const std::size_t before = frames_.size();
    std::vector<Frame> kept;
    kept.reserve(frames_.size() / 2 + 2);
    for (std::size_t i = 0; i < frames_.size(); ++i)
      if (i % 2 == 0 || i + 1 == frames_.size() || (keep && *keep == frames_[i].mark.id))
        kept.push_back(frames_[i]);
    frames_ = std::move(kept);
    thinned_ += before - frames_.size();
  }

  void thin(std::optional<std::uint64_t> keep) {
    if (dropVertexSteps(keep))
      recount();
    // Halving until within the budget; three frames (the first, the one on
    // screen, the newest) are the least it keeps, whatever their cost.
    while (bytes_ > budget_ && frames_.size() > 3) {
      const std::size_t n = frames_.size();
      dropEveryOther(keep);
      recount();
      if (frames_.size() == n)
        break;
    }
  }

  // bytes_ from the frames: each distinct positions array, key and
  // difference list once (frames share them only with their neighbours).
  void recount() {
    bytes_ = 0;
    const void* lastPositions = nullptr;
    const void* lastKey = nullptr;
    const void* lastDelta = nullptr;
    for (const Frame& f : frames_) {
      bytes_ += f.bytes;
      if (f.positions.get() != lastPositions)
        bytes_ += f.positions->size() * sizeof(Vec);
      if (f.key.get() != lastKey)
        bytes_ += f.key->size() * sizeof(std::uint32_t);
      if (f.delta && f.delta.get() != lastDelta)
        bytes_ += f.delta->size() * sizeof((*f.delta)[0]);
      lastPositions = f.positions.get();
      lastKey = f.key.get();
      lastDelta = f.delta.get();
    }
  }

  std::vector<Frame> frames_;
  std::size_t budget_;
  std::size_t bytes_ = 0;
  std::size_t thinned_ = 0;
  std::size_t lastFrameBytes_ = 0;
  std::size_t keyBytes_ = 0;
  std::shared_ptr<const Mesh> base_; // the scene's first state: the properties the arrays do not carry
  std::uint64_t nextId_ = 0;
};

} // namespace vdt
