#include "app/impact_assessment.h"

#include <cmath>
#include <string>

#include "theory/material_relations.h"
#include "theory/overlap_depth.h"
#include "theory/predictions.h"
#include "theory/sound_speed.h"
#include "theory/wavefront_force.h"

namespace sid {

namespace {

nlohmann::json solution_json(const theory::Solution& s, double radius) {
  if (!s.value) return {{"value", nullptr}, {"reason", s.reason}};
  return {{"value_m", *s.value}, {"value_over_R", *s.value / radius}};
}

nlohmann::json check(const std::string& what, double value, double limit, bool pass,
                     const std::string& note) {
  return {{"check", what},
          {"value", value},
          {"limit", limit},
          {"status", pass ? "pass" : "warn"},
          {"note", note}};
}

// The measured bulk packing: phi0 of the start's Voronoi cells as `sid prepare` defines it.
double measured_phi0(const nlohmann::json& dilation) {
  if (!dilation.is_object() || !dilation.contains("start_packing")) return std::nan("");
  const double phi = dilation["start_packing"].value("bulk_phi0", 0.0);
  return phi > 0 ? phi : std::nan("");
}

}  // namespace

nlohmann::json assess_impact(const RunConfig& cfg, const nlohmann::json& results, std::int64_t lost) {
  const Species& s0 = cfg.species.front();
  theory::Parameters p;
  p.youngs_modulus = s0.youngs_modulus, p.poisson_ratio = s0.poisson_ratio, p.density = s0.density;
  p.radius = s0.radius, p.piston_velocity = cfg.impact->v0;
  p.gravity = -cfg.sim.gravity[2], p.friction = cfg.interaction.friction;
  p.cohesion_energy_density = cfg.interaction.cohesion_energy_density;
  const double phi = measured_phi0(results.value("dilation", nlohmann::json()));
  p.packing_fraction = std::isfinite(phi) ? phi : 0.59;  // the medium preset when the bed was not measured
  const double R = p.radius;
  nlohmann::json out;
  // The theory's inputs, so a collected summary alone is enough for `sid fit` (eq. 11 per run).
  out["inputs"] = {{"youngs_modulus_Pa", p.youngs_modulus},
                   {"poisson_ratio", p.poisson_ratio},
                   {"density_kg_per_m3", p.density},
                   {"radius_m", R},
                   {"v0_m_per_s", p.piston_velocity},
                   {"gravity_m_per_s2", p.gravity},
                   {"friction", p.friction},
                   {"cohesion_energy_density_Pa", p.cohesion_energy_density},
                   {"phi0", p.packing_fraction}};
  if (!theory::validate(p).empty() || p.gravity <= 0) {
    out["theory"] = {{"skipped", "the theory needs g > 0 and the paper's parameter ranges"}};
    return out;
  }
  const theory::Prediction pr = theory::predict(p);
  const nlohmann::json& sensors = results.value("sensors", nlohmann::json());
  // This bed's depth (the grain line above the floor), not the paper's 160 R, for c0.
  const double H = sensors.is_object() ? sensors.value("grain_line_m", 0.0) - cfg.sim.domain.lo[2] : 0.0;
  const double c0_floor = H > 0 ? theory::sound_speed_at_depth(p.youngs_modulus, p.poisson_ratio, p.density,
                                                               R, p.packing_fraction, p.gravity, H)
                                : pr.c0_floor;
  const double c0_mean = H > 0
                             ? theory::sound_speed_depth_average(p.youngs_modulus, p.poisson_ratio, p.density,
                                                                 R, p.packing_fraction, p.gravity, H)
                             : pr.c0_mean;
  // delta_0(z) per sensor row beside the measured one (eq. 4 at the row's middle depth).
  nlohmann::json rows = nlohmann::json::array();
  if (sensors.is_object() && sensors.contains("region"))
    for (const auto& r : sensors["region"]["per_row"]) {
      const double depth = r["depth_over_R"].get<double>() * R;
      const double f0 = theory::overburden_force(p.density, p.packing_fraction, depth, R, p.gravity);
      rows.push_back({{"depth_over_R", r["depth_over_R"]},
                      {"delta_0_theory_m", theory::hertz_overlap(f0, pr.k_hertz)},
                      {"delta_0_measured_m", r["delta_0_m"]["mean"]},
                      {"F_m_measured_N", r["F_m_N"]["mean"]}});
    }
  out["theory"] = {{"phi0_used", p.packing_fraction},
                   {"phi0_from", std::isfinite(phi) ? "the start's Voronoi cells (as sid prepare's phi0)"
                                                    : "0.59 (not measured)"},
                   {"F_m3d_N", pr.F_m3d},
                   {"F_m3d_range_N",
                    {pr.F_m3d * (theory::kScalingCoefficient - theory::kScalingCoefficientSigma) /
                         theory::kScalingCoefficient,
                     pr.F_m3d * (theory::kScalingCoefficient + theory::kScalingCoefficientSigma) /
                         theory::kScalingCoefficient}},
                   {"F_p_1d_N", pr.F_p_1d},
                   {"delta_m_m", pr.delta_m},
                   {"bed_depth_m", H},
                   {"c0_floor_m_per_s", c0_floor},
                   {"c0_mean_m_per_s", c0_mean},
                   {"tau_c_s", pr.tau_c},
                   {"L_e_m_per_s", pr.L_e},
                   {"z_LD", solution_json(pr.z_LD, R)},
                   {"R_c", solution_json(pr.R_c, R)},
                   {"delta_0_per_row", rows}};
  // The C_1 that the paper's F_m rule implies on this run (eq. 12 is linear in C_1).
  if (sensors.is_object() && sensors.contains("paper_wavefront") && pr.F_m3d > 0) {
    nlohmann::json c1;
    for (const char* which : {"this_bed", "paper_bed"})
      if (const auto& w = sensors["paper_wavefront"][which]; w.contains("F_m_N"))
        c1[which] = w["F_m_N"].get<double>() / pr.F_m3d * theory::kScalingCoefficient;
    out["theory"]["C_1_from_paper_F_m"] = c1;
  }
  // Validity lines.
  nlohmann::json v = nlohmann::json::array();
  const double dt_ratio = cfg.sim.dt / pr.tau_c;
  v.push_back(check("dt / tau_c", dt_ratio, 0.01, dt_ratio < 0.01, "the paper's time-step criterion"));
  if (sensors.is_object() && sensors.contains("region")) {
    const nlohmann::json& reg = sensors["region"];
    const double vm = reg["v_m_m_per_s"]["mean"].get<double>();
    v.push_back(check("v_m / L_e", vm / pr.L_e, 1.0, vm <= pr.L_e,
                      "particle speed above the elastic limit: real grains would yield"));
    const double dm = reg["delta_m_m"]["mean"].get<double>() / R;
    v.push_back(check("delta_m / R", dm, 0.01, dm < 0.01, "Hertz contact beyond small strain"));
  }
  if (sensors.is_object() && sensors.contains("overlaps_above_1pct_R"))
    v.push_back(check("sensors with delta_m > 1 % R", sensors["overlaps_above_1pct_R"].get<double>(), 0.0,
                      sensors["overlaps_above_1pct_R"].get<double>() == 0, "fraction of the sensors"));
  v.push_back(check("lost grains", static_cast<double>(lost), 0.0, lost == 0, "grains that left the box"));
  out["validity"] = v;
  // The regime: energetic when the predicted loft depth exceeds the channel, outbursts when v0 < c0.
  nlohmann::json regime;
  if (pr.z_LD.value && H > 0)
    regime["predicted"] = *pr.z_LD.value > H ? "energetic (z_LD beyond the channel depth)" : "gentle";
  regime["outbursts_expected"] = p.piston_velocity < c0_mean;
  const nlohmann::json& dil = results.value("dilation", nlohmann::json());
  const bool landed = results.value("end_reason", std::string()).rfind("the wave reached", 0) == 0;
  if (dil.is_object() && dil.contains("z_SD_over_R"))
    regime["measured"] = !landed ? "undetermined: the run ended before the lofted grains landed"
                         : dil["z_SD_over_R"].is_string() ? "energetic (dilation reaches the floor)"
                                                          : "gentle";
  out["regime"] = regime;
  return out;
}

}  // namespace sid
