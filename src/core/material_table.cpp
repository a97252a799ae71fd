#include "core/material_table.h"

namespace sid {

MaterialTable::MaterialTable(const std::vector<Species>& species, const InteractionParams& ip)
    : n_(static_cast<int>(species.size())),
      species_(species),
      ip_(ip),
      table_(species.size() * species.size()) {
  const double damping = -2.0 * std::sqrt(5.0 / 6.0) * restitution_beta(ip.restitution);
  for (int a = 0; a < n_; ++a)
    for (int b = 0; b < n_; ++b) {
      PairConstants& c = table_[a * n_ + b];
      c.E_eff = effective_youngs(species[a], species[b]);
      c.G_eff = effective_shear(species[a], species[b]);
      c.damping_factor = damping;
      c.shear_damping_ratio = std::sqrt(4.0 * c.G_eff / c.E_eff);
      c.friction = ip.friction;
      c.rolling_friction = ip.rolling_friction;
      c.rolling_damping = ip.rolling_damping;
      c.cohesion = ip.cohesion_energy_density;
    }
}

}  // namespace sid
