#pragma once
// Binary elastic Hertz impact: maximum overlap, peak force and contact duration (paper eq. 8, PHYSICS.md V2
// and D4). M = m* (effective mass), E_eq = E*, R = R*, V = relative approach speed.

namespace sid::theory {

// The paper's rounded prefactor in eq. 8.
inline constexpr double kPaperContactTimePrefactor = 2.94;

// Exact Hertz constant C_H = 2 int_0^1 dx / sqrt(1 - x^{5/2}) = (4/5) sqrt(pi) Gamma(2/5) / Gamma(9/10)
// = 2.9432752...; tau = C_H delta_max / V.
double hertz_contact_time_constant();
// delta_max = (15 m* V^2 / (16 E* sqrt(R*)))^{2/5} [m].
double hertz_max_overlap(double effective_mass, double effective_modulus, double effective_radius,
                         double approach_speed);
// F_max = k delta_max^{3/2} [N].
double hertz_max_force(double effective_mass, double effective_modulus, double effective_radius,
                       double approach_speed);
// Paper eq. 8 with a given prefactor: C (M^2 / ((16/15)^2 E_eq^2 R V))^{1/5} [s].
double contact_time(double effective_mass, double effective_modulus, double effective_radius,
                    double approach_speed, double prefactor);
// Paper eq. 8 as printed (prefactor 2.94); reproduces the paper's tau_c columns.
double paper_contact_time(double effective_mass, double effective_modulus, double effective_radius,
                          double approach_speed);
// Exact Hertz contact time (prefactor C_H, 0.11 % above the paper's 2.94).
double hertz_contact_time(double effective_mass, double effective_modulus, double effective_radius,
                          double approach_speed);

}  // namespace sid::theory
