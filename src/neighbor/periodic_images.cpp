#include "neighbor/periodic_images.h"

namespace sid {

void PeriodicImages::build(ParticleStore& s, const Domain& d, double range) {
  ghosts_.clear();
  for (int a = 0; a < 3; ++a) {
    if (!d.periodic[a]) continue;
    const std::size_t n_now = s.size();  // images of earlier axes are imaged again: corners
    for (std::size_t i = 0; i < n_now; ++i) {
      const double p = s.x[i][a] + s.img[i][a] * d.length(a);
      const bool all = s.mover(i);
      for (int dir : {+1, -1}) {
        const bool near = dir > 0 ? p < d.lo[a] + range : p >= d.hi[a] - range;
        if (!(near || all)) continue;
        auto code = s.img[i];
        code[a] = static_cast<std::int8_t>(code[a] + dir);
        const std::size_t g = s.add_ghost(i, code);
        ghosts_.emplace_back(static_cast<std::int32_t>(g), static_cast<std::int32_t>(i));
      }
    }
  }
}

void PeriodicImages::update(ParticleStore& s) const {
  for (const auto& [g, src] : ghosts_) copy_particle<kGhostForward>(s, src, s, g);
}

}  // namespace sid
