#pragma once
// Draws a tetrahedral mesh (TetMesh) coloured by one value per tet: the
// visible tets' faces (tet_geometry3.h: slice, filter, shrink), lit by a
// light at the camera, with their edges, then the colour bar and the title
// line as in 2D (picture_layout.h's metrics, screen_overlay.h's drawing).
//
// GPU data: the triangle list of buildTetGeometry, rebuilt on the CPU (at
// draw, or on a thread of its own: buildInBackground) and uploaded when the
// mesh, the values or the geometry options change (the slice and the filter
// change which faces exist, so there is nothing to keep between them);
// colour range, lighting and wireframe are uniforms and cost no upload.
//
// Needs a current OpenGL 3.3 core context with GL loaded, for construction,
// every call and destruction: all on the thread that owns the context.
#include "core/tet/quality3.h" // kRegularTetDihedralDeg
#include "core/tet/tet_mesh.h"
#include "render/view/picture_layout.h"
#include "render/view/tet_geometry3.h"
#include "render/view/view3.h"

#include <glm/vec4.hpp>

#include <memory>
#include <optional>
#include <span>
#include <string>

namespace vdt::render {

struct Style3 {
  TetGeometryOptions geometry; // shrink 0.9, slice through the middle of x

  // Colours: the value range; automatic takes the data's minimum and maximum.
  std::string quantityName = "min dihedral angle (deg)";
  bool autoRange = false;
  double rangeLo = 0.0; // the minimum dihedral angle's range: flat to regular
  double rangeHi = kRegularTetDihedralDeg;

  // Lighting, in linear light: ambient + diffuse * cos(angle to the light) +
  // specular highlight. The light sits at the camera, a little above and to
  // the left of it, so faces turned towards the viewer differ in brightness.
  float ambient = 0.3f;
  float diffuse = 0.7f;
  float specular = 0.06f;
  float shininess = 32.0f;
  glm::vec3 lightFromCamera{-0.45f, 0.55f, 1.0f}; // view space: x right, y up, z towards the viewer

  bool showEdges = true;
  float edgeWidth = 1.0f;      // pixels at uiScale 1
  float edgeFadeLength = 5.0f; // faces thinner than this on screen fade their edges

  // Faces turned away from the eye are skipped (half the work): the drawn
  // faces close every visible solid, so none of them can be seen. Off, a
  // picture of a broken mesh (holes, faces of three tets) shows both sides.
  bool cullBackFaces = true;

  bool showLegend = true;
  bool showTitle = true;
  std::string title; // empty: "N vertices, M tets (K shown)"
  float uiScale = 1.0f;
  float textScale = 2.0f;

  // sRGB colours.
  glm::vec4 background{1.0f, 1.0f, 1.0f, 1.0f};
  glm::vec4 edgeColor{0.06f, 0.06f, 0.08f, 0.9f};
  glm::vec4 noValueColor{0.6f, 0.6f, 0.6f, 1.0f};
  glm::vec4 textColor{0.1f, 0.1f, 0.1f, 1.0f};

  bool clear = true;
};

// Text sizes of a 3D picture: layout2's, from uiScale and textScale.
UiMetrics uiMetrics3(const Style3& style);
// The colour bar at the right edge, as layout2's legendLayout2 places it,
// except that the quantity's name reads upwards right of the tick labels:
// labelPos is the top-left corner of the box it fills.
LegendLayout legendLayout3(const Style3& style, int width, int height);
// The part of the picture the mesh is framed in: left of the legend, below
// the title line.
PixelRect meshArea3(const Style3& style, int width, int height);
// The view at the given angles that frames `bounds` in meshArea3.
View3 fitView3(const Box3& bounds, const Style3& style, int width, int height, double yawDeg = 30.0,
               double pitchDeg = 20.0);

class MeshRenderer3 {
public:
  MeshRenderer3();
  ~MeshRenderer3();

  // Takes a copy of the mesh and its per-tet values (NaN or missing: no
  // value, drawn in noValueColor). Throws std::invalid_argument for a tet
  // naming a vertex that does not exist, keeping the previous mesh.
  void setMesh(const TetMesh& mesh, std::span<const double> values);
  // Shares the mesh instead (a snapshot's, never changed), with its face
  // neighbours (null: matched here, as above). Also throws when the
  // neighbours are not as many as the tets.
  void setMesh(std::shared_ptr<const TetMesh> mesh, std::shared_ptr<const TetNeighbours> neighbours,
               std::span<const double> values);
  // New values for the same tets (cheaper: the face neighbours are kept).
  void setValues(std::span<const double> values);
  // New positions for the same connectivity (a vertex-moving optimiser).
  // Throws std::invalid_argument when the count differs.
  void setPositions(std::span<const glm::dvec3> points);

  // Draws into the current framebuffer's (0, 0, width, height), setting the
  // viewport, depth test and blending it needs; clears when style.clear.
  void draw(const View3& view, const Style3& style, int width, int height);

  // From now on the triangles are built on a thread of their own
  // (tet_geometry_builder3.h) and draw() shows the last finished ones, a
  // frame or two behind the mesh, so that it never waits for a build; the
  // very first draw waits. Off (the default, for pictures): built at draw.
  void buildInBackground(bool on);
  // Waits until the triangles of the current mesh, values and these options
  // are in the buffer (before a screenshot). Nothing to do when off.
  void finishGeometry(const TetGeometryOptions& options);
  // Whether background triangles are not in the buffer yet: the window
  // should keep drawing frames until they are.
  bool geometryPending() const;

  Box3 bounds() const;
  // Minimum and maximum of the finite values.
  std::optional<std::pair<double, double>> dataRange() const;
  // The range the colours use for this style.
  std::pair<double, double> displayRange(const Style3& style) const;
  // Of the last draw.
  std::size_t drawnTriangles() const;
  std::size_t visibleTets() const;
  // How often the triangle list was rebuilt and uploaded (tests).
  std::uint64_t geometryUploads() const;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

} // namespace vdt::render
