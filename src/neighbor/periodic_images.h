#pragma once
// Periodic images on one rank: ghosts of every particle within `range` of a periodic face (corners too).
// A ghost stores its source's unshifted x plus an image code; the plan is replayed every step.
#include <cstdint>
#include <vector>

#include "core/domain.h"
#include "core/particle_store.h"

namespace sid {

class PeriodicImages {
 public:
  // Appends image ghosts to `s`; movers (kinematic particles) get images in every periodic direction
  // because they travel far between rebuilds.
  void build(ParticleStore& s, const Domain& d, double range);
  // Copies the kGhostForward fields (x, v, w) of each ghost from its source, in creation order (images of
  // images come after).
  void update(ParticleStore& s) const;
  std::size_t size() const { return ghosts_.size(); }

 private:
  std::vector<std::pair<std::int32_t, std::int32_t>> ghosts_;  // (ghost index, source index)
};

// Position at which particle i is binned and seen by neighbors: x + img * L.
inline Vec3 image_position(const ParticleStore& s, std::size_t i, const Domain& d) {
  Vec3 p = s.x[i];
  for (int a = 0; a < 3; ++a)
    if (s.img[i][a] != 0) p[a] += s.img[i][a] * d.length(a);
  return p;
}

}  // namespace sid
