#pragma once
// Per species-pair contact constants, mixed exactly as LIGGGHTS global_properties.cpp does.
#include <cmath>
#include <vector>

#include "core/species.h"

namespace sid {

struct PairConstants {
  double E_eff = 0;                // E* = [(1-nu_a^2)/E_a + (1-nu_b^2)/E_b]^-1
  double G_eff = 0;                // G* = [2(2-nu_a)(1+nu_a)/E_a + 2(2-nu_b)(1+nu_b)/E_b]^-1
  double damping_factor = 0;       // -2 sqrt(5/6) beta >= 0, so gamma = damping_factor * sqrt(S m*)
  double shear_damping_ratio = 0;  // gamma_t / gamma_n = sqrt(S_t / S_n) = sqrt(4 G* / E*)
  double friction = 0;             // mu
  double rolling_friction = 0;     // mu_r
  double rolling_damping = 0;      // eta_r
  double cohesion = 0;             // k_c
};

// beta = ln e / sqrt(ln^2 e + pi^2); e = 1 gives 0.
inline double restitution_beta(double e) {
  const double le = std::log(e);
  return le / std::sqrt(le * le + M_PI * M_PI);
}
inline double effective_youngs(const Species& a, const Species& b) {
  return 1.0 / ((1 - a.poisson_ratio * a.poisson_ratio) / a.youngs_modulus +
                (1 - b.poisson_ratio * b.poisson_ratio) / b.youngs_modulus);
}
inline double effective_shear(const Species& a, const Species& b) {
  return 1.0 / (2 * (2 - a.poisson_ratio) * (1 + a.poisson_ratio) / a.youngs_modulus +
                2 * (2 - b.poisson_ratio) * (1 + b.poisson_ratio) / b.youngs_modulus);
}

class MaterialTable {
 public:
  MaterialTable() = default;
  MaterialTable(const std::vector<Species>& species, const InteractionParams& ip);

  int species_count() const { return n_; }
  const PairConstants& pair(int a, int b) const { return table_[a * n_ + b]; }
  // A grain of species a on a wall made of species w: the pair constants of (a, w).
  const PairConstants& wall(int a, int w) const { return table_[a * n_ + w]; }
  const Species& species(int a) const { return species_[a]; }
  const InteractionParams& interaction() const { return ip_; }

 private:
  int n_ = 0;
  std::vector<Species> species_;
  InteractionParams ip_;
  std::vector<PairConstants> table_;
};

}  // namespace sid
