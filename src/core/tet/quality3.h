#pragma once
// Quality measures of tetrahedra (SPEC §1.4, Klingner & Shewchuk): dihedral
// angles, their sines, volume–length and radius ratio. Geometry only; the
// energy ratio lives with the energy in optim (evaluate3.h).
#include <array>
#include <atomic>
#include <cstdint>
#include <glm/vec3.hpp>
#include <span>
#include <vector>

namespace vdt {

// arccos(1/3) in degrees: every dihedral angle of the regular tet, and the
// most that a tet's smallest one can be (the top of its colour scale).
inline constexpr double kRegularTetDihedralDeg = 70.528779365509308630;

struct TetQuality {
  // Interior dihedral angles in degrees at the edges 01, 02, 03, 12, 13, 23
  // (the order of tet_energy.h). Orientation does not matter: an inverted
  // tet has the angles of its mirror image. A flat tet gets 0° and 180°.
  std::array<double, 6> dihedralDeg{};
  double minDihedralDeg = 0.0, maxDihedralDeg = 0.0;
  double minSine = 0.0;      // min over the six angles of sin θ; regular 2√2/3
  double volumeLength = 0.0; // 6√2·V / l_rms³ with V signed: 1 regular, < 0 inverted
  double radiusRatio = 0.0;  // 3r/R: 1 regular, 0 flat (unsigned)
};

// "Positive" is TetComplex's orientation: orient3d(p0, p1, p2, p3) > 0.
// Accurate on slivers (every angle is an atan2 of two well-conditioned
// terms, no arccos), independent of scale (edge vectors are rescaled by a
// power of two, so huge or tiny tets neither overflow nor underflow).
// Coincident points give all-zero values.
TetQuality tetQuality(const glm::dvec3& p0, const glm::dvec3& p1, const glm::dvec3& p2, const glm::dvec3& p3);

// tetQuality of every tet, in order, computed in parallel (for colouring and
// histograms). Vertex ids must index `points` (not checked). Once *cancel
// is raised (it may be null) the remaining blocks are skipped and the
// result means nothing: the visualiser's worker abandons a snapshot so.
std::vector<TetQuality> tetQualities(std::span<const glm::dvec3> points,
                                     std::span<const std::array<std::uint32_t, 4>> tets,
                                     const std::atomic<bool>* cancel = nullptr);

} // namespace vdt
