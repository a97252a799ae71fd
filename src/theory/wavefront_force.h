#pragma once
// Peak contact force in a solitary-wave front: Pal et al. (2014) for a 1-D chain (paper eq. 10) and the
// paper's 3-D scaling (eq. 11). m is the particle mass (not m*), k = (4/3) E* sqrt(R*) (PHYSICS.md V7, D11).

namespace sid::theory {

// Pal's coefficient in eq. 10.
inline constexpr double kPalCoefficient = 0.719;
// The paper's fitted 3-D coefficient C_1 = (7.3 +- 3.2) x 10^-3 (eq. 11, mean and spread of the r^2 > 0.99
// fits).
inline constexpr double kScalingCoefficient = 7.3e-3;
inline constexpr double kScalingCoefficientSigma = 3.2e-3;

// Eq. 10: F_p = 0.719 (m^3 E*^2 R* v0^6)^{1/5} [N].
double pal_peak_force(double mass, double effective_modulus, double effective_radius, double impact_speed);
// Energy estimate k (5 m v0^2 / (4 k))^{3/5} [N]: all impactor energy (1/2) m v0^2 stored as (2/5) k
// delta^{5/2}.
double energy_peak_force(double stiffness, double mass, double impact_speed);
// Eq. 11: F_m,3D = C_1 k (5 m v0^2 / (4 k))^{3/5} [N].
double wavefront_force_3d(double scaling_coefficient, double stiffness, double mass, double impact_speed);

}  // namespace sid::theory
