#include "decomposition/migration_plan.h"

namespace sid {

MigrationPlan plan_migration(const ParticleStore& s, const SlabDecomposition& slabs, int rank) {
  MigrationPlan p;
  p.to.resize(slabs.ranks());
  for (std::size_t i = 0; i < s.n_owned(); ++i) {
    const int dest = slabs.owner(s.x[i][0]);
    if (dest == rank) continue;
    p.to[dest].push_back(static_cast<std::int32_t>(i));
    p.leaving.push_back(i);
  }
  return p;
}

}  // namespace sid
