#pragma once
// Quasi-static overburden and the initial overlap it causes (paper eqs. 3-4, PHYSICS.md V8), with and without
// SJKR cohesion. Depth z is measured down from the free surface, in metres (not z/R).

namespace sid::theory {

// Overburden on one grain at depth z, eq. 3: F0 = rho phi z pi R^2 g [N].
double overburden_force(double density, double packing_fraction, double depth, double radius, double gravity);
// Hertz overlap under a normal load F: delta = (F / k)^{2/3} [m].
double hertz_overlap(double force, double stiffness);
// Initial overlap at depth z, eq. 4 exactly as printed: 2 (3 (1-nu^2) F0 / (4E))^{2/3} / R^{1/3} [m].
// Identical to hertz_overlap(F0, k) with k = (4/3) E* sqrt(R*).
double paper_initial_overlap(double youngs_modulus, double poisson_ratio, double radius, double overburden);

// SJKR contact area of two identical spheres at overlap delta: pi (R delta - delta^2 / 4) [m^2],
// the paper's A_c = -(pi/4)(delta^2 - 4 R delta).
double sjkr_area_pair(double radius, double overlap);
// SJKR contact area of a sphere on a plane: pi (2 R delta - delta^2) [m^2].
double sjkr_area_wall(double radius, double overlap);
// Cohesive (attractive) force magnitude k_c A [N].
double cohesive_force(double cohesion_energy_density, double area);

// Static overlap of a cohesive pair under load F >= 0: the largest root of
// k delta^{3/2} - k_c pi (R delta - delta^2/4) = F (the stable equilibrium; at F = 0 the cohesive one).
// Returns a negative value only if no root exists (cannot happen for F >= 0 and finite inputs).
double cohesive_pair_overlap(double force, double stiffness, double cohesion_energy_density, double radius);
// Same for a sphere on a plane of the grain's material: k_w delta^{3/2} - k_c pi (2 R delta - delta^2) = F.
double cohesive_wall_overlap(double force, double wall_stiffness, double cohesion_energy_density,
                             double radius);

}  // namespace sid::theory
