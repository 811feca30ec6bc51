#pragma once
// Draws a MeshState2: triangles filled by a per-triangle quantity through the
// colour map, edges, fixed vertices, the edges flipped in the last iteration,
// a highlighted triangle, then the colour bar and the title line.
//
// GPU data (the libigl-viewer model: a CPU copy plus what changed):
//  - positions: one float2 per vertex, relative to an origin near the mesh
//    (precision when zoomed in), as a vertex buffer and, through a buffer
//    texture, readable by the edge and dot shaders;
//  - connectivity: the triangle index buffer, the unique edges, the fixed
//    vertices;
//  - values: one float per triangle in a buffer texture; the fragment shader
//    reads texel gl_PrimitiveID. This keeps triangles indexed and shared
//    vertices shared, so moving vertices uploads 8 bytes per vertex and
//    changing the quantity 4 bytes per triangle, where expanding to three
//    vertices per triangle would re-upload 3 vertices per triangle for both.
// Edges and dots are instanced screen-space quads with analytic
// anti-aliasing: widths are in pixels at any zoom, and core profile's
// glLineWidth (1 only) is not needed.
//
// Needs a current OpenGL 3.3 core context with GL loaded, for construction,
// every call and destruction: all on the thread that owns the context.
#include "core/tri/mesh_state2.h"
#include "render/view/style2.h"
#include "render/view/view2.h"

#include <cstdint>
#include <memory>
#include <optional>

namespace vdt::render {

// How often each kind of data went to the GPU (for tests and statistics).
struct UploadCounters {
  std::uint64_t connectivity = 0; // triangle indices, edges, fixed vertices
  std::uint64_t positions = 0;
  std::uint64_t values = 0;  // the per-triangle quantity being shown
  std::uint64_t flipped = 0; // flipped-edge list
};

class MeshRenderer2 {
public:
  MeshRenderer2();
  ~MeshRenderer2();

  // Takes the state's data, uploading what changed since the last update:
  // connectivity when connectivityVersion (or the triangle or vertex count)
  // differs, positions when positionsVersion (or the vertex count) differs.
  // Versions are compared for equality: a new scene must not reuse the
  // previous one's numbers. Throws std::invalid_argument for a triangle
  // naming a vertex that does not exist.
  void update(const MeshState2& state);
  // Forgets what was uploaded: the next update uploads everything.
  void invalidate();

  // Draws into the current framebuffer's (0, 0, width, height). Sets the
  // viewport, blending and depth state it needs; clears when style.clear.
  void draw(const View2& view, const Style2& style, int width, int height);

  const UploadCounters& uploads() const;
  // Unique edges of the last state's triangles.
  std::size_t edgeCount() const;
  // Bounding box of the last state's positions (empty before the first).
  Box2 bounds() const;
  // Minimum and maximum of the finite values of q in the last state.
  std::optional<std::pair<float, float>> dataRange(Quantity2 q) const;
  // The range the colours use for this style: fixed, or from the data.
  std::pair<float, float> displayRange(const Style2& style) const;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

} // namespace vdt::render
