#pragma once
// Offscreen pictures for the headless subcommands (`vdt render`, the PNGs
// of `vdt optimize`), drawn by the same renderer as the window.
#include "core/tet/tet_mesh.h"
#include "core/tri/mesh2.h"

#include <string>

namespace vdt {

struct PictureOptions {
  int width = 1280;
  int height = 800;
  // 2D: energy-ratio | min-angle | radius-ratio; 3D: min-dihedral |
  // energy-ratio | radius-ratio. Empty: energy-ratio (2D), min-dihedral (3D).
  std::string colorBy;
  std::string title; // empty: "iteration K   E = ..."
};

// The largest side of a picture or a window (--size).
inline constexpr int kMaxPictureSide = 16384;

// Parses "WxH" (e.g. 1920x1080), each side 16 to kMaxPictureSide; throws
// InputError naming the option.
void parseSize(const std::string& text, int& width, int& height);

void writeMeshPicture2(const Mesh2& mesh, int iteration, double energy, const PictureOptions& options,
                       const std::string& path);

// A 3D mesh: the cut-away view (tets behind a slice through the middle,
// shrunk), coloured per tet, with a colour bar.
void writeMeshPicture3(const TetMesh& mesh, const PictureOptions& options, const std::string& path);

} // namespace vdt
