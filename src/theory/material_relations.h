#pragma once
// Grain-level relations of Frizzell & Hartzell (2024) with the conventions of ../shared/PHYSICS.md section 0
// and D1: identical spheres, effective (starred) quantities as LIGGGHTS and the authors' MATLAB compute them.
// SI units throughout.

namespace sid::theory {

// The paper's "elastic limit" L_e equals this fraction of c_m in every table entry (inferred, not stated in
// the paper): it reads as a 1-D yield strain, since particle speed = strain x wave speed.
inline constexpr double kElasticLimitStrain = 2e-4;

// Particle mass (4/3) pi R^3 rho [kg].
double particle_mass(double radius, double density);
// Effective modulus of two identical grains, E* = E / (2 (1 - nu^2)) [Pa].
double effective_modulus(double youngs_modulus, double poisson_ratio);
// Effective radius of two identical grains, R* = R / 2 [m].
double effective_radius(double radius);
// Hertz stiffness k = (4/3) E* sqrt(R*) [N/m^1.5]; F = k delta^{3/2}. The paper's "(4/3) E R^{1/2}" (D1).
double hertz_stiffness(double effective_modulus, double effective_radius);
// Hertz stiffness of a grain pair from the raw material constants.
double pair_hertz_stiffness(double youngs_modulus, double poisson_ratio, double radius);
// Material (P-wave) sound speed of the solid, eq. 7: sqrt((1-nu) E / ((1+nu)(1-2nu) rho)) [m/s].
double material_sound_speed(double youngs_modulus, double poisson_ratio, double density);
// The paper's elastic limit L_e = kElasticLimitStrain * c_m [m/s] (inferred from its tables).
double elastic_limit_speed(double material_sound_speed);

}  // namespace sid::theory
