#pragma once
// The ideal hyperbolic tetrahedron over a triangle, in the upper half-space
// model: the picture that says why a triangle's energy is its
// Λ(α) + Λ(β) + Λ(γ) (SPEC §1.1). Its four ideal vertices are the
// triangle's three vertices on the boundary plane and the point at
// infinity. Its faces: three vertical walls over the triangle's edges, and
// the part of the hemisphere over the triangle's circumcircle that lies
// above the triangle. The dihedral angle at the vertical edge over a vertex
// is the triangle's angle there, and the volume is the sum of the three
// Lobachevsky terms: 3Λ(π/3) at most, for the equilateral triangle.
//
// Geometry for the picture (the window draws it: ui/widgets/half_space_picture.h),
// in the frame where the circumcircle is the unit circle about the origin
// and z is up: the picture is the same for every triangle of the same shape.
#include <array>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <vector>

namespace vdt {

struct IdealTetrahedron {
  std::array<glm::dvec2, 3> vertices; // on the unit circle, counter-clockwise
  // Radians: the dihedral angles between the walls at the vertical edges,
  // which are the triangle's angles.
  std::array<double, 3> angles{};
  std::array<double, 3> lambda{}; // Λ(angle)
  double volume = 0.0;            // their sum: the triangle's energy
  // The vertical edges go up to infinity; the picture cuts them here.
  double top = 1.6;
  // Arc i: where the wall over edge i (vertices i, i+1) meets the
  // hemisphere, a half circle over the edge from vertex i to vertex i+1.
  std::array<std::vector<glm::dvec3>, 3> arcs;
  // The floor face: the hemisphere above the triangle, as triangles (three
  // points each) lifted from a subdivision of the triangle.
  std::vector<std::array<glm::dvec3, 3>> floor;
  std::vector<glm::dvec3> circumcircle;            // on the plane z = 0, closed
  std::vector<std::vector<glm::dvec3>> hemisphere; // meridians and parallels, for orientation
};

// The tetrahedron over triangle (a, b, c), which must be positively
// oriented and not flat; `samples` points per arc.
IdealTetrahedron idealTetrahedron(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c,
                                  int samples = 40);

} // namespace vdt
