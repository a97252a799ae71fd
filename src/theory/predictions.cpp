#include "theory/predictions.h"

#include "theory/contact_time.h"
#include "theory/material_relations.h"
#include "theory/overlap_depth.h"
#include "theory/sound_speed.h"
#include "theory/wavefront_force.h"

namespace sid::theory {

namespace {

// The loft solves with C_1 shifted by delta; a non-positive C_1 has no wavefront force and no answer.
Solution with_coefficient(const Parameters& p, double delta,
                          Solution (*solve)(const Parameters&, LoftConvention)) {
  Parameters q = p;
  q.scaling_coefficient += delta;
  if (q.scaling_coefficient <= 0) return {std::nullopt, "C_1 - sigma <= 0: no wavefront force"};
  return solve(q, {});
}

}  // namespace

Prediction predict(const Parameters& p) {
  Prediction out;
  out.inputs = p;
  out.mass = particle_mass(p.radius, p.density);
  out.E_eq = effective_modulus(p.youngs_modulus, p.poisson_ratio);
  out.R_eff = effective_radius(p.radius);
  out.k_hertz = hertz_stiffness(out.E_eq, out.R_eff);
  out.c_m = material_sound_speed(p.youngs_modulus, p.poisson_ratio, p.density);
  out.L_e = elastic_limit_speed(out.c_m);
  const double m_eff = out.mass / 2;  // identical spheres
  out.tau_c = paper_contact_time(m_eff, out.E_eq, out.R_eff, p.piston_velocity);
  out.tau_c_hertz = hertz_contact_time(m_eff, out.E_eq, out.R_eff, p.piston_velocity);
  out.dt_max = 0.01 * out.tau_c;

  out.channel_depth = kPaperChannelDepthRadii * p.radius;
  const double f0 = overburden_force(p.density, p.packing_fraction, out.channel_depth, p.radius, p.gravity);
  out.delta0_floor = paper_initial_overlap(p.youngs_modulus, p.poisson_ratio, p.radius, f0);
  out.delta0_floor_cohesive = cohesive_pair_overlap(f0, out.k_hertz, p.cohesion_energy_density, p.radius);
  out.c0_floor =
      sound_speed_from_overlap(p.youngs_modulus, p.poisson_ratio, p.density, p.radius, out.delta0_floor);
  out.c0_mean = sound_speed_depth_average(p.youngs_modulus, p.poisson_ratio, p.density, p.radius,
                                          p.packing_fraction, p.gravity, out.channel_depth);

  out.F_p_1d = pal_peak_force(out.mass, out.E_eq, out.R_eff, p.piston_velocity);
  out.F_m3d = wavefront_force_3d(p.scaling_coefficient, out.k_hertz, out.mass, p.piston_velocity);
  out.delta_m = hertz_overlap(out.F_m3d, out.k_hertz);
  out.F_c_m = cohesive_force(p.cohesion_energy_density, sjkr_area_pair(p.radius, out.delta_m));

  out.z_LD = loft_depth(p);
  out.R_c = critical_radius(p);
  out.z_LD_low = with_coefficient(p, -kScalingCoefficientSigma, loft_depth);
  out.z_LD_high = with_coefficient(p, kScalingCoefficientSigma, loft_depth);
  out.R_c_low = with_coefficient(p, -kScalingCoefficientSigma, critical_radius);
  out.R_c_high = with_coefficient(p, kScalingCoefficientSigma, critical_radius);
  out.z_LD_no_self_weight = loft_depth(p, {.self_weight = false, .cohesion = true});
  out.R_c_no_cohesion = critical_radius(p, {.self_weight = true, .cohesion = false});
  // Eq. 12 treats the wavefront as compressing grains beyond their static overlap; deeper than that the
  // cohesion difference changes sign and the balance no longer means what the paper intends.
  if (out.z_LD.value) {
    const double d0 = loft_balance(p, *out.z_LD.value).overlap_initial;
    if (d0 > out.delta_m)
      out.warnings.push_back(
          "z_LD lies where the static overlap delta_0 exceeds the wavefront overlap delta_m: "
          "outside the assumptions of eq. 12");
  }
  return out;
}

}  // namespace sid::theory
