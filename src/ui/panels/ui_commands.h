#pragma once
// What the panels hand back to the app: the commands the user gave this
// frame, in the order given, and the keys that give them. Plain data; the
// app applies commands to the worker and the renderer. A dimension's own
// commands and the view settings its panels edit in place are in
// ui_commands2.h and ui_commands3.h.
#include "core/points/scenes.h"
#include "optim/scheme/scheme.h"

#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace vdt::ui {

// Play until paused or converged. perFrame 0: as fast as the worker goes
// (the window shows the newest iteration each frame); K > 0: at most K
// iterations per displayed frame, so every step can be watched.
struct Play {
  int perFrame = 0;
};
// The iterations-per-frame control changed (applies to a run in progress).
struct SetPace {
  int perFrame = 0;
};
struct Pause {};
struct Step {
  int n = 1;
};
struct StepVertex {}; // thesis scheme: the next vertex only
struct Reset {};
// The optimiser's options of the dimension (Optimizer2Options, Optimizer3Options).
template <class Options> struct SetOptions { Options options; };
struct Regenerate {
  SceneSpec spec;
};
struct LoadFile {
  std::string path;
};
struct Screenshot {
  int scale = 1;          // 1, 2 or 4 times the window's size
  bool withPanels = true; // false: the mesh view alone
};
struct ExportMesh {
  std::string path;
};
struct ExportHistory {
  std::string path;
};
struct FitView {}; // frame the whole mesh again
// The timeline: show the state of frame `id`; go on from the one shown.
struct ShowFrame {
  std::uint64_t id = 0;
};
struct ResumeHere {};
// The split view: a second worker runs `energy` on the same scene beside
// the first, in the right half of the mesh view (off: the second goes).
struct SetSplit {
  bool on = false;
  Energy energy = Energy::Odt;
};

// The commands of a dimension: those above, then its view's own.
template <class Options, class... ViewCommands>
using UiCommandOf = std::variant<Play, Pause, SetPace, Step, StepVertex, Reset, SetOptions<Options>,
                                 Regenerate, LoadFile, Screenshot, ExportMesh, ExportHistory, FitView,
                                 ShowFrame, ResumeHere, SetSplit, ViewCommands...>;

// The commands of one frame, for the 2D (UiCommand2) and the 3D (UiCommand3)
// variants alike.
template <class Command> struct CommandList {
  std::vector<Command> list;

  // Built in place: moving a whole command makes g++ 12 warn (falsely)
  // about the strings of the alternatives it does not hold.
  template <class T> void push(T c) { list.emplace_back(std::in_place_type<T>, std::move(c)); }
  void clear() { list.clear(); }
  bool empty() const { return list.empty(); }

  template <class T> std::size_t count() const {
    std::size_t k = 0;
    for (const auto& c : list)
      k += std::holds_alternative<T>(c) ? 1 : 0;
    return k;
  }
};

// Key codes as ImGui::IsKeyPressed takes them in 1.86: the backend's own
// codes. The defaults are GLFW's; -1 turns a shortcut off.
struct KeyMap {
  int playPause = 32;   // Space
  int step = 262;       // Right arrow
  int stepAlt = 78;     // N
  int reset = 82;       // R
  int stepVertex = 86;  // V (thesis scheme)
  int screenshot = 83;  // S
  int fitView = 70;     // F
  int hidePanels = 258; // Tab: the mesh takes the whole window
  int split = 68;       // D: the split view on/off (two energies side by side)
  // The timeline: Left one state back, Home the first, End the newest
  // (Right steps, or goes one state forward while looking back).
  int frameBack = 263;  // Left arrow
  int frameFirst = 268; // Home
  int frameLast = 269;  // End
};

} // namespace vdt::ui
