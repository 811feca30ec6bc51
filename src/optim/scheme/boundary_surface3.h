#pragma once
// The curved parts of a 3D domain's boundary for --boundary slide
// (boundary_slide.h, issue 12). A vertex that slides on a curved part moves
// in its tangent plane and is then lifted onto a smooth surface through the
// input's boundary: the PN triangles of Vlachos et al. (2001), one cubic
// patch per input boundary face, built from the face's corners and their
// normals (Max's weights, exact on a sphere). Each patch passes through the input's vertices and
// its boundary curves depend only on their edge, so the patches join without
// gaps, and a lifted vertex lies on a surface that follows the input's
// curvature instead of its flat faces' chords (which would cut into a
// sphere by the faces' sagitta).
//
// A trial position q is lifted by its closest point on the input's flat
// faces near where the vertex was (found by walking from face to face), and
// that point's barycentric coordinates evaluated on the face's patch.
#include "core/tet/tet_complex.h"

#include <array>
#include <cstdint>
#include <glm/vec3.hpp>
#include <vector>

namespace vdt {

class BoundarySurface3 {
public:
  BoundarySurface3() = default;
  // The boundary faces of `mesh` (the ghost tets' finite faces) as they are now.
  explicit BoundarySurface3(const TetComplex& mesh);

  // v (a boundary vertex) lies on a smooth part: around it, each two
  // boundary faces across an edge at v have normals within featureDeg of
  // each other (a dihedral angle above 180° − featureDeg), and its faces
  // close a fan.
  bool smoothAt(VertexId v, double featureDeg) const;

  // Follows v from its input position on.
  void track(VertexId v);
  // q on the surface near v's last settled place (v tracked).
  glm::dvec3 lift(VertexId v, const glm::dvec3& q) const;
  // v is at p now (on the surface): its place for the next lifts.
  void settle(VertexId v, const glm::dvec3& p);
  // The unit surface normal at v's settled place (outward).
  glm::dvec3 normal(VertexId v) const;
  // The input's boundary faces (a domain's boundary faces never flip).
  const std::vector<std::array<VertexId, 3>>& faces() const { return face_; }
  bool tracked(VertexId v) const { return v < placeIndex_.size() && placeIndex_[v] >= 0; }

private:
  struct Place {
    std::uint32_t face = 0;
    glm::dvec3 bary{1.0, 0.0, 0.0};
  };
  // The face near `from` whose flat triangle is closest to q, and q's
  // closest point there in barycentric coordinates.
  Place closest(std::uint32_t from, const glm::dvec3& q) const;
  glm::dvec3 patchPoint(const Place& at) const;

  std::vector<glm::dvec3> point_;                 // the input's points
  std::vector<glm::dvec3> normal_;                // per boundary vertex, unit, outward
  std::vector<std::array<VertexId, 3>> face_;     // the boundary faces
  std::vector<glm::dvec3> faceNormal_;            // unit, outward
  std::vector<std::uint32_t> faceStart_, faceOf_; // vertex -> its faces (CSR)
  std::vector<std::int32_t> placeIndex_;          // per vertex: index into place_, -1 untracked
  std::vector<Place> place_;
};

} // namespace vdt
