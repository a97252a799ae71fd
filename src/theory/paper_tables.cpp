#include "theory/paper_tables.h"

#include <array>
#include <optional>

namespace sid::theory {

namespace {

constexpr std::optional<double> kNA = std::nullopt;

constexpr std::array<PaperLoftDepthRow, 21> kLoft{{
    {"youngs_modulus", 5e6, "E = 5 MPa", 2.42, 12.6},
    {"youngs_modulus", 50e6, "E = 50 MPa", 6.53, 31.7},
    {"youngs_modulus", 500e6, "E = 500 MPa", 16.83, 79.5},
    {"youngs_modulus", 5e9, "E = 5 GPa", 42.69, 199.8},
    {"youngs_modulus", 50e9, "E = 50 GPa", 107.64, 501.8},
    {"density", 800, "rho = 0.8 g/cc", 3.97, 19.9},
    {"density", 3000, "rho = 3 g/cc", 2.23, 11.7},
    {"density", 10000, "rho = 10 g/cc", 1.28, 7.2},
    {"density", 25000, "rho = 25 g/cc", 0.81, 5.0},
    {"gravity", 0.1, "g = 0.1 m/s^2", 43.74, 204.8},
    {"gravity", 1.625, "g = 1.625 m/s^2", 2.69, 12.6},
    {"gravity", 3.721, "g = 3.721 m/s^2", 1.18, 5.5},
    {"gravity", 9.8, "g = 9.8 m/s^2", 0.45, 2.1},
    {"cohesion_energy_density", 0, "k_c = 0 kPa", 2.44, 12.6},
    {"cohesion_energy_density", 100, "k_c = 0.1 kPa", 2.44, 12.6},
    {"cohesion_energy_density", 1000, "k_c = 1 kPa", 2.42, 12.6},
    {"cohesion_energy_density", 10000, "k_c = 10 kPa", 2.25, 12.6},
    {"friction", 0, "mu = 0", kNA, kNA},
    {"friction", 0.4, "mu = 0.4", 0.81, 5.0},
    {"friction", 1.0, "mu = 1", 2.42, 12.6},
    {"friction", 1.8, "mu = 1.8", 4.58, 22.7},
}};

constexpr double kR = 1.25e-3;
constexpr std::string_view kTauTypo = "printed tau_c is a typo; its own dt/tau_c column implies sid's value";

constexpr std::array<PaperTimestepRow, 23> kTimestep{{
    {"E", 5e6, 2500, kR, 10.0, 1e-6, 47.1, 2.166e-4, 0.46, 9.4, ""},
    {"E", 20e6, 2500, kR, 20.0, 1e-6, 94.2, 1.733e-4, 0.92, 18.9,
     "printed tau_c is a typo (sid 1.083e-4 matches dt/tau_c 0.92 %); printed c_m 94.2 truncates 94.28"},
    {"E", 20e6, 2500, kR, 10.0, 1e-6, 94.2, 1.990e-4, 0.81, 18.9, kTauTypo},
    {"E", 50e6, 2500, kR, 31.623, 1e-6, 149.1, 6.848e-4, 1.46, 29.81,
     "printed tau_c is a typo: exponent -5, not -4"},
    {"E", 50e6, 2500, kR, 10.0, 1e-6, 149.1, 8.622e-5, 1.15, 29.81, ""},
    {"E", 200e6, 2500, kR, 63.24, 1e-7, 298.1, 3.424e-5, 0.29, 59.63, ""},
    {"E", 200e6, 2500, kR, 10.0, 1e-7, 298.1, 4.952e-5, 0.20, 59.63, ""},
    {"E", 500e6, 2500, kR, 100.0, 1e-7, 471.4, 2.166e-5, 0.46, 94.28, ""},
    {"E", 500e6, 2500, kR, 10.0, 1e-7, 471.4, 3.432e-5, 0.29, 94.28, ""},
    {"E", 5e9, 2500, kR, 316.23, 1e-7, 1490.7, 6.848e-6, 1.46, 298.14, ""},
    {"E", 5e9, 2500, kR, 10.0, 1e-7, 1490.7, 1.366e-5, 0.73, 298.14, ""},
    {"rho", 5e6, 800, kR, 10.0, 1e-6, 83.3, 1.373e-4, 0.73, 16.7, ""},
    {"rho", 5e6, 1500, kR, 10.0, 1e-6, 60.9, 1.765e-4, 0.57, 12.2, ""},
    {"rho", 5e6, 2500, kR, 10.0, 1e-6, 47.1, 2.166e-4, 0.46, 9.4, ""},
    {"rho", 5e6, 5000, kR, 10.0, 1e-6, 33.3, 2.858e-4, 0.35, 6.7, ""},
    {"rho", 5e6, 10000, kR, 10.0, 1e-6, 23.6, 3.771e-4, 0.27, 4.7, ""},
    {"rho", 5e6, 15000, kR, 10.0, 1e-6, 19.2, 4.434e-4, 0.23, 3.8, ""},
    {"rho", 5e6, 25000, kR, 10.0, 1e-6, 14.9, 5.440e-4, 0.18, 3.0, ""},
    {"R", 5e6, 2500, 0.125e-3, 10.0, 1e-7, kNA, 2.166e-5, 0.46, 9.43, ""},
    {"R", 5e6, 2500, 0.5e-3, 10.0, 1e-7, kNA, 8.663e-5, 1.15, 9.43,
     "printed dt/tau_c 1.15 % fits dt = 1e-6, not the printed 1e-7 (0.115 %)"},
    {"R", 5e6, 2500, kR, 10.0, 1e-6, kNA, 2.166e-4, 0.46, 9.43, ""},
    {"R", 5e6, 2500, 5e-3, 10.0, 1e-6, kNA, 8.663e-4, 0.12, 9.43, ""},
    {"R", 5e6, 2500, 12.5e-3, 10.0, 1e-6, kNA, 2.17e-3, 0.046, 9.43, ""},
}};

constexpr double kG = 1.625;
constexpr std::array<PaperSoundSpeedRow, 17> kSound{{
    {"E = 5 MPa (base)", 5e6, 2500, kR, kG, 0.62, 8.65, ""},
    {"E = 50 MPa", 50e6, 2500, kR, kG, 0.62, 18.64, ""},
    {"E = 500 MPa", 500e6, 2500, kR, kG, 0.62, 40.17, ""},
    {"E = 5 GPa", 5e9, 2500, kR, kG, 0.62, 86.54, ""},
    {"E = 50 GPa", 50e9, 2500, kR, kG, 0.62, 186.44, ""},
    {"rho = 0.8 g/cc", 5e6, 800, kR, kG, 0.62, 12.65, ""},
    {"rho = 10 g/cc", 5e6, 10000, kR, kG, 0.62, 5.45, ""},
    {"rho = 25 g/cc", 5e6, 25000, kR, kG, 0.62, 4.02, ""},
    {"R = 125 um (medium bed)", 5e6, 2500, 0.125e-3, kG, 0.58, 5.83, ""},
    {"R = 0.5 mm (medium bed; also the v0 sweep)", 5e6, 2500, 0.5e-3, kG, 0.58, 7.35, ""},
    {"R = 1.25 mm (printed as the compact base)", 5e6, 2500, kR, kG, 0.62, 8.65,
     "printed value repeats the compact base row; with phi = 0.58 the ratio would be 1.069"},
    {"R = 5 mm (medium bed)", 5e6, 2500, 5e-3, kG, 0.58, 10.78, ""},
    {"R = 12.5 mm (medium bed)", 5e6, 2500, 12.5e-3, kG, 0.58, 12.56, ""},
    {"g = 0.1 m/s^2", 5e6, 2500, kR, 0.1, 0.62, 5.44, ""},
    {"g = 3.721 m/s^2", 5e6, 2500, kR, 3.721, 0.62, 9.93, ""},
    {"g = 9.8 m/s^2", 5e6, 2500, kR, 9.8, 0.62, 11.68, ""},
    {"lunar-like (E = 500 MPa, rho = 3 g/cc, R = 125 um)", 500e6, 3000, 0.125e-3, kG, 0.58, 25.47, ""},
}};

}  // namespace

std::span<const PaperLoftDepthRow> paper_loft_depth_table() {
  return kLoft;
}
std::span<const PaperTimestepRow> paper_timestep_table() {
  return kTimestep;
}
std::span<const PaperSoundSpeedRow> paper_sound_speed_table() {
  return kSound;
}

}  // namespace sid::theory
