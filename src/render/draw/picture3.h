#pragma once
// One picture of a tetrahedral mesh without a window, like picture2.h
// for 2D: an OSMesa context, a MeshRenderer3, one draw (multisampled, so the
// silhouettes are smooth in a figure), the pixels. For `vdt render` and
// `vdt optimize` on 3D meshes, and tests.
#include "core/tet/tet_mesh.h"
#include "render/draw/mesh_renderer3.h"
#include "render/gl/image.h"

#include <span>
#include <string>

namespace vdt::render {

struct Picture3Options {
  int width = 1280;
  int height = 800;
  // The camera, fitted to the mesh's bounding box beside the legend.
  double yawDeg = 30.0;
  double pitchDeg = 20.0;
  double zoom = 1.0; // > 1 moves closer than the fit
  // Slice (default through the middle of x), shrink, filter, wireframe,
  // value range, title, colours. Style3::quantityName is replaced by the
  // quantityName argument where that is not empty.
  Style3 style;
  // Samples per pixel for anti-aliasing (clamped to what GL offers; 1: none).
  int samples = 4;
};

// Throws std::runtime_error when no context can be made, std::invalid_argument
// for a tet naming a missing vertex.
Image renderPicture3(const TetMesh& mesh, std::span<const double> perTetValue,
                     const std::string& quantityName, const Picture3Options& options);

// renderPicture3, then writePng (vdt::InputError when the file cannot be
// written).
void writePicture3(const TetMesh& mesh, std::span<const double> perTetValue, const std::string& quantityName,
                   const Picture3Options& options, const std::string& pngPath);

} // namespace vdt::render
