#pragma once
// The Lobachevsky function Λ(θ) = −∫₀^θ log|2 sin t| dt (SPEC §1.1).
namespace vdt {

// Accurate to ~1e-15 absolute for every finite θ (odd, period π; about 5e-16 measured against mpmath,
// huge θ included), and to ~1e-15 relative near 0. Λ(0) = 0 exactly; NaN for NaN or ±inf. No allocation,
// about 20 ns: it is called for every angle of every triangle in each optimiser iteration.
double lobachevsky(double theta);

// Λ'(θ) = −log|2 sin θ| (+inf at multiples of π).
double lobachevskyDerivative(double theta);

} // namespace vdt
