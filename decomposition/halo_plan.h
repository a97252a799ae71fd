#pragma once
// Which owned particles of a slab become ghosts on which rank: the halo plan, pure (no MPI), so it can be
// tested alone. MpiSlabExchange carries it out (build_halo, then forward every step with the same lists).
#include <cstdint>
#include <vector>

#include "core/particle_store.h"

namespace sid {

struct HaloPlan {
  std::vector<std::int32_t> to_left;   // owned free particles within `range` of the lower face, index order
  std::vector<std::int32_t> to_right;  // the same for the upper face
  std::vector<std::int32_t> movers;    // owned kinematic movers: copied to every other rank
};

// The plan of a slab [lo, hi) whose neighbors across the lower / upper face exist or not. Movers are never
// in the face lists: every rank gets them anyway, and they cross faces between rebuilds.
HaloPlan plan_halo(const ParticleStore& s, double lo, double hi, double range, bool has_left, bool has_right);

}  // namespace sid
