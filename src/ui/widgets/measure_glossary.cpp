#include "ui/widgets/measure_glossary.h"

#include <array>
#include <utility>

namespace vdt::ui {
namespace {

constexpr std::array<std::pair<std::string_view, const char*>, 30> kTips{{
    {"energy", "The sum over the elements of the volume of the ideal hyperbolic simplex over each one; the "
               "optimiser raises it, and it is largest for regular elements."},
    {"energy ratio",
     "The energy divided by that of as many regular (equilateral) elements: 1 would mean every "
     "element is regular."},
    {"min angle", "The smallest interior angle of all triangles: one small angle is one bad triangle."},
    {"pull",
     "This angle's share of the tet's energy gradient (the energy falls as the 10 angles grow, so the "
     "gradient is the sum of their pulls; the shares add up to 100 %, < marks the strongest)."},
    {"max angle", "The largest interior angle of all triangles: near 180 deg a triangle is flat."},
    {"min dihedral", "The smallest angle between two faces of a tet, over all tets: near 0 deg is a sliver."},
    {"max dihedral",
     "The largest angle between two faces of a tet, over all tets: near 180 deg a tet is flat."},
    {"angles 50-70 deg", "The share of interior angles within 10 deg of the equilateral 60 deg."},
    {"min angle < 30 deg", "The share of triangles whose smallest angle is below 30 deg."},
    {"rho in [0.9, 1.1]",
     "The cross ratio rho of an interior edge is |ac| |bd| / (|ad| |bc|) over its two "
     "triangles (a, b, c) and (b, a, d); it is 1 for two equilateral triangles. The share of "
     "edges near 1."},
    {"min dihedral < 10 deg", "The share of tets whose smallest dihedral angle is below 10 deg (slivers)."},
    {"min dihedral < 20 deg", "The share of tets whose smallest dihedral angle is below 20 deg."},
    {"interior slivers",
     "Tets with four interior vertices and a dihedral angle below 10 deg: those the optimiser "
     "could still move away (a tet on the fixed boundary may be held flat by it)."},
    {"Delaunay", "Every interior facet passes the exact empty-circle (2D) or empty-sphere (3D) test; the "
                 "boundary and constraints are not tested."},
    {"faces not Delaunay",
     "Interior faces that fail the empty-sphere test because no flip could remove them (a "
     "domain keeps them rather than rebuild over its holes)."},
    {"flips last iteration",
     "Edge (2D) or face and edge (3D) flips the Delaunay repair made after the last move."},
    {"2-3 / 3-2 / 4-4",
     "The flips by kind: 2 tets into 3 across a face, 3 into 2 around an edge, 4 into 4 around "
     "an edge with a coplanar ring."},
    {"repair path",
     "How the last iteration restored the Delaunay property: by flips alone, or a rebuild when "
     "flips got stuck."},
    {"max move", "The longest distance a vertex moved in the last iteration."},
    {"iteration time", "Wall time of the last iteration: energy and gradient, the move, the repair."},
    {"vertices", "Vertices in the mesh; those on the boundary (or hull) stay fixed."},
    {"dihedral (deg)",
     "The angle between the two faces of the tet at this edge; the ideal 4-simplex over the tet "
     "has the same angle at its face over this edge."},
    {"phi (deg)",
     "The angle the ideal 4-simplex has at the hyperbolic face over this triangle, between it and "
     "the vertical wall over the opposite vertex; with the six dihedral angles it gives the energy."},
    {"dE/dp", "The energy's gradient at this vertex: the direction its move raises the energy fastest."},
    {"Lambda(angle)",
     "The Lobachevsky term Lambda(angle) = -integral of log|2 sin t| from 0 to the angle: the triangle's "
     "energy is the sum of its three."},
    {"angle (deg)", "The triangle's interior angle at this vertex."},
    {"vertex step", "The thesis scheme's single step (V): the vertex that moved, by eps along its normalised "
                    "gradient."},
    {"energy change", "How much this step (the move and the flips after it) changed the mesh's energy."},
    {"stuck repairs", "Repairs in this iteration whose flips got stuck."},
    {"iterations rebuilt",
     "Iterations whose repair fell back to rebuilding the Delaunay tetrahedralisation."},
}};

} // namespace

const char* measureTip(std::string_view label) {
  while (!label.empty() && label.front() == ' ')
    label.remove_prefix(1);
  for (const auto& [key, tip] : kTips)
    if (key == label)
      return tip;
  return nullptr;
}

} // namespace vdt::ui
