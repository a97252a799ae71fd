// The halo and migration plans (decomposition/halo_plan, migration_plan): which owned particles become
// ghosts on which neighbor and which leave for which rank, decided without MPI.
#include <gtest/gtest.h>

#include <vector>

#include "core/particle_store.h"
#include "decomposition/halo_plan.h"
#include "decomposition/migration_plan.h"
#include "decomposition/slab_decomposition.h"

using namespace sid;

namespace {

// Owned particles at these x (y = z = 0); the ones listed in `movers` are kinematic movers.
ParticleStore at_x(const std::vector<double>& xs, const std::vector<int>& movers = {}) {
  ParticleStore s;
  for (std::size_t i = 0; i < xs.size(); ++i)
    s.add_owned(static_cast<std::int64_t>(i), 0, 1e-3, 1e-5, Vec3(xs[i], 0, 0), Vec3::Zero(), Vec3::Zero());
  for (int m : movers) s.flags[m] = kFrozen | kMover;
  return s;
}

using Idx = std::vector<std::int32_t>;

}  // namespace

TEST(HaloPlan, FaceListsAndMovers) {
  // Slab [1, 2), range 0.25: the lower band is x < 1.25, the upper one x >= 1.75.
  const ParticleStore s = at_x({1.0, 1.1, 1.25, 1.5, 1.74, 1.75, 1.99, 1.2, 1.8}, {7, 8});
  const HaloPlan both = plan_halo(s, 1.0, 2.0, 0.25, true, true);
  EXPECT_EQ(both.to_left, (Idx{0, 1}));
  EXPECT_EQ(both.to_right, (Idx{5, 6}));
  EXPECT_EQ(both.movers, (Idx{7, 8})) << "movers go to every rank, never in a face list";
  // A closed end sends nothing across it; a slab thinner than two ranges sends a particle both ways.
  const HaloPlan first = plan_halo(s, 1.0, 2.0, 0.25, false, true);
  EXPECT_TRUE(first.to_left.empty());
  EXPECT_EQ(first.to_right, (Idx{5, 6}));
  const HaloPlan thin = plan_halo(s, 1.0, 2.0, 0.6, true, true);
  EXPECT_EQ(thin.to_left, (Idx{0, 1, 2, 3}));
  EXPECT_EQ(thin.to_right, (Idx{3, 4, 5, 6}));
}

TEST(MigrationPlan, WhoLeavesToWhere) {
  // Four slabs of one unit each over [0, 4).
  const SlabDecomposition slabs = SlabDecomposition::uniform(SlabGeometry{0.0, 4.0, 1.0, 1.0, false}, 4);
  const ParticleStore s = at_x({1.5, 0.5, 3.2, 1.0, 2.0, 1.99, -0.5, 2.5});
  const MigrationPlan p = plan_migration(s, slabs, 1);
  ASSERT_EQ(p.to.size(), 4u);
  EXPECT_EQ(p.to[0], (Idx{1, 6})) << "outside the box goes to the nearer end rank";
  EXPECT_TRUE(p.to[1].empty());
  EXPECT_EQ(p.to[2], (Idx{4, 7}));
  EXPECT_EQ(p.to[3], (Idx{2})) << "any destination, not only a neighbor";
  EXPECT_EQ(p.leaving, (std::vector<std::size_t>{1, 2, 4, 6, 7}));
}
