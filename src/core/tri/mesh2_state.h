#pragma once
// A 2D mesh's state split into its positions and its connectivity, for
// keeping many states of one run compactly (the window's timeline): the
// connectivity as one flat array of words, which two states of a run
// share almost entirely (a flip rewires a few halfedges), so a state can be
// stored as the few words that differ from an earlier one.
#include "core/tri/mesh2.h"

#include <cstdint>
#include <vector>

namespace vdt {

// The vertex positions, indexed by vertex index.
std::vector<glm::dvec2> meshPositions(const Mesh2& mesh);
// Sets every vertex's position (one per vertex, z = 0); the connectivity
// stays as it is.
void setMeshPositions(Mesh2& mesh, const std::vector<glm::dvec2>& positions);

// The element counts, each vertex's outgoing halfedge, each halfedge's
// target, next and face, each face's halfedge, and every element's status
// bits (deleted, feature = constrained, ...): everything flips change.
std::vector<std::uint32_t> connectivityArrays(const Mesh2& mesh);
// Writes `arrays` (from connectivityArrays of a state of the same run) into
// `mesh`, which must have the same element counts (flips keep them): its
// properties stay, its connectivity becomes that state's. Throws
// std::invalid_argument when the counts differ.
void setConnectivityArrays(Mesh2& mesh, const std::vector<std::uint32_t>& arrays);

} // namespace vdt
