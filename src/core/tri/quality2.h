#pragma once
// Quality measures of 2D triangulations (SPEC §1.4) and edge cross ratios
// (SPEC §1.2). Geometry only; the energy ratio lives with the energy in optim.
#include "core/tri/mesh2.h"

#include <array>
#include <glm/vec2.hpp>
#include <vector>

namespace vdt {

// Interior angles (radians) at a, b, c: atan2(|cross|, dot), accurate for
// needles and caps where the arccos of a dot product is not.
std::array<double, 3> angles2(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c);

// 2r/R (1 for the equilateral triangle, 0 for a degenerate one).
double radiusRatio2(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c);

// ρ_AB = |CA|·|DB| / (|CB|·|DA|) for interior edge AB with C on one side and D
// on the other (SPEC §1.2). ρ = 1 is the thesis' stationarity condition.
double crossRatio(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c, const glm::dvec2& d);

// Cross ratios of all interior edges, in edge order.
std::vector<double> interiorCrossRatios(const Mesh2& mesh);

// Counts of values (degrees) in [k·binDeg, (k+1)·binDeg) over [0, 180); 180°
// itself goes to the last bin.
std::vector<std::size_t> histogramDegrees(const std::vector<double>& degrees, double binDeg = 1.0);

} // namespace vdt
