#pragma once
// The Lobachevsky function Λ(θ) = −∫₀^θ log|2 sin t| dt (SPEC §1.1).
namespace vdt {

// Accurate to ~1e-15 absolute for every finite θ (odd, period π).
double lobachevsky(double theta);

// Λ'(θ) = −log|2 sin θ| (+inf at multiples of π).
double lobachevskyDerivative(double theta);

} // namespace vdt
