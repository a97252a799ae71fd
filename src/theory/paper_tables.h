#pragma once
// The paper's printed analytic columns, as data for `sid predict --paper-table` (which prints them beside
// sid's recomputation). Tests keep their own copies of these numbers on purpose.
#include <optional>
#include <span>
#include <string_view>

namespace sid::theory {

// Table "loft depth": one parameter varied from the base case (v0 = 10 m/s, phi = 0.62, theta = 1 deg).
struct PaperLoftDepthRow {
  std::string_view parameter;  // command-line name, value in command-line units
  double value;
  std::string_view label;         // as printed, e.g. "5 (MPa)"
  std::optional<double> z_LD_cm;  // printed loft depth [cm]; n/a for mu = 0
  std::optional<double> R_c_mm;   // printed critical radius [mm]
};
std::span<const PaperLoftDepthRow> paper_loft_depth_table();

// Tables "E_dt_check", "rho_dt_check" and "particle_size_timestep".
struct PaperTimestepRow {
  std::string_view table;  // "E", "rho" or "R"
  double youngs_modulus, density, radius, piston_velocity, dt;
  std::optional<double> c_m;       // printed [m/s]
  double tau_c;                    // printed [s]
  double dt_percent;               // printed Delta t / tau_c [%]
  std::optional<double> L_e_mm_s;  // printed [mm/s]
  std::string_view note;           // where the printed row is inconsistent (PHYSICS.md V2)
};
std::span<const PaperTimestepRow> paper_timestep_table();

// Table "validity", column c0 (averaged over 160 R).
struct PaperSoundSpeedRow {
  std::string_view label;
  double youngs_modulus, density, radius, gravity;
  double packing_fraction;  // the bed's fill: 0.62 compact, 0.58 medium (the R sweep, lunar-like)
  double c0;                // printed [m/s]
  std::string_view note;
};
std::span<const PaperSoundSpeedRow> paper_sound_speed_table();

}  // namespace sid::theory
