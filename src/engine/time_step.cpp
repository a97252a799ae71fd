#include "engine/time_step.h"

#include <algorithm>
#include <cmath>

#include "theory/contact_time.h"

namespace sid {

double min_hertz_contact_time(const MaterialTable& mt, double r_min, int wall_species, double speed) {
  double tau = 1e300;
  const int n = mt.species_count();
  for (int a = 0; a < n; ++a) {
    const double Ra = r_min > 0 ? r_min : mt.species(a).radius;
    const double ma = 4.0 / 3.0 * M_PI * Ra * Ra * Ra * mt.species(a).density;
    for (int b = 0; b < n; ++b) {
      const double Rb = r_min > 0 ? r_min : mt.species(b).radius;
      const double mb = 4.0 / 3.0 * M_PI * Rb * Rb * Rb * mt.species(b).density;
      tau = std::min(tau, theory::hertz_contact_time(ma * mb / (ma + mb), mt.pair(a, b).E_eff,
                                                     Ra * Rb / (Ra + Rb), speed));
    }
    // A wall is a half-space of the wall species: m* = m, R* = R.
    tau = std::min(tau, theory::hertz_contact_time(ma, mt.pair(a, wall_species).E_eff, Ra, speed));
  }
  return tau;
}

}  // namespace sid
