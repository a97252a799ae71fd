#include "decomposition/halo_plan.h"

namespace sid {

HaloPlan plan_halo(const ParticleStore& s, double lo, double hi, double range, bool has_left,
                   bool has_right) {
  HaloPlan p;
  for (std::size_t i = 0; i < s.n_owned(); ++i) {
    const auto k = static_cast<std::int32_t>(i);
    if (s.mover(i)) {
      p.movers.push_back(k);
      continue;
    }
    if (has_left && s.x[i][0] < lo + range) p.to_left.push_back(k);
    if (has_right && s.x[i][0] >= hi - range) p.to_right.push_back(k);
  }
  return p;
}

}  // namespace sid
