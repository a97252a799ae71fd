#pragma once
// Which owned particles leave a slab, and for which rank: the migration plan, pure (no MPI).
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/particle_store.h"
#include "decomposition/slab_decomposition.h"

namespace sid {

struct MigrationPlan {
  std::vector<std::vector<std::int32_t>> to;  // to[r]: owned particles that go to rank r, index order
  std::vector<std::size_t> leaving;           // all of them, index order (ParticleStore::remove_owned)
};

// Any destination is allowed: after a rebalance a particle may belong several slabs away.
MigrationPlan plan_migration(const ParticleStore& s, const SlabDecomposition& slabs, int rank);

}  // namespace sid
