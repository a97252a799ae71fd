#pragma once
// Bulk sound speed of the pre-compressed bed, paper eq. 5 (Nesterenko eq. 1.7 with the sqrt(3)/2 factor of
// Frizzell & Hartzell 2023), and its depth average. Depth z is in metres below the free surface.

namespace sid::theory {

// The paper's channel depth in particle radii (20 cm of 1.25 mm grains); c0 is averaged over it.
inline constexpr double kPaperChannelDepthRadii = 160.0;

// Eq. 5: c0 = (sqrt(3)/2) sqrt( E (2R)^{1/2} / (3 (1-nu^2) m) * delta0^{1/2} * 6 R^2 ) [m/s].
double sound_speed_from_overlap(double youngs_modulus, double poisson_ratio, double density, double radius,
                                double initial_overlap);
// c0 at depth z, with delta0 from eq. 4 (no cohesion, as the paper evaluates it).
double sound_speed_at_depth(double youngs_modulus, double poisson_ratio, double density, double radius,
                            double packing_fraction, double gravity, double depth);
// Continuous depth average of c0 over 0..H. With delta0 from eq. 4, c0 grows as z^{1/6}, so the average is
// exactly (6/7) c0(H).
double sound_speed_depth_average(double youngs_modulus, double poisson_ratio, double density, double radius,
                                 double packing_fraction, double gravity, double channel_depth);

}  // namespace sid::theory
