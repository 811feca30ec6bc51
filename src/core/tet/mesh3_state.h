#pragma once
// A tet complex's state split into its points and the rest, the 3D side of
// core/tri/mesh2_state.h (the same four calls), for the window's timeline.
#include "core/tet/tet_complex.h"

#include <cstdint>
#include <vector>

namespace vdt {

inline std::vector<glm::dvec3> meshPositions(const TetComplex& mesh) {
  return mesh.points();
}
inline void setMeshPositions(TetComplex& mesh, const std::vector<glm::dvec3>& positions) {
  for (std::size_t v = 0; v < positions.size(); ++v)
    mesh.setPoint(static_cast<VertexId>(v), positions[v]);
}
inline std::vector<std::uint32_t> connectivityArrays(const TetComplex& mesh) {
  return mesh.connectivityArrays();
}
inline void setConnectivityArrays(TetComplex& mesh, const std::vector<std::uint32_t>& arrays) {
  mesh.setConnectivityArrays(arrays);
}

} // namespace vdt
