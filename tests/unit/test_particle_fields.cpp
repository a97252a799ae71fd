// The one declaration of the per-particle fields (core/particle_fields.h): what each message carries, that
// it round-trips through pack / unpack, that capture / restore keep every checkpointed field bit for bit,
// and that the checkpoint's datasets keep the names and order files of format 4 have. Wall histories are
// sparse (core/wall_history_table.h): they must move, migrate and checkpoint with their grain all the same.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>
#include <string>
#include <type_traits>
#include <vector>

#include "core/field_packing.h"
#include "core/particle_store.h"
#include "engine/simulation.h"
#include "support/base_case.h"

using namespace sid;

namespace {

// Every entry of every field of every particle different, so a misplaced byte shows.
ParticleStore filled_store(std::size_t n, int walls) {
  ParticleStore s;
  s.set_wall_count(walls);
  for (std::size_t i = 0; i < n; ++i) {
    const double u = 1.0 + 0.1 * static_cast<double>(i);
    s.add_owned(100 + i, static_cast<int>(i % 3), 1e-3 * u, 2e-5 * u, Vec3(u, 2 * u, 3 * u),
                Vec3(-u, 0.5 * u, 7 * u), Vec3(u * u, -u, 0.25 * u), static_cast<std::uint8_t>(i % 2));
    s.f[i] = Vec3(11 * u, 12 * u, 13 * u);
    s.t[i] = Vec3(21 * u, 22 * u, 23 * u);
    s.x_at_build[i] = Vec3(31 * u, 32 * u, 33 * u);
    s.wall_touch[i] = static_cast<std::uint8_t>(i + 1);
    if (i % 3 == 1) continue;  // one grain in three touches no wall: it holds no block
    for (int k = 0; k < walls; ++k) {
      s.wall_history.at(i, k).xi = Vec3(u, k, 1);
      s.wall_history.at(i, k).Mh = Vec3(k, u, 2);
    }
  }
  return s;
}

bool same_wall_history(const ParticleFields& a, std::size_t ia, const ParticleFields& b, std::size_t ib) {
  for (int k = 0; k < a.n_walls; ++k)
    if (std::memcmp(static_cast<const void*>(&a.wall_history.get(ia, k)),
                    static_cast<const void*>(&b.wall_history.get(ib, k)), sizeof(ContactHistory)) != 0)
      return false;
  return true;
}

template <class V>
bool same_bytes(const V& a, std::size_t ia, const V& b, std::size_t ib, std::size_t per) {
  return std::memcmp(static_cast<const void*>(&a[ia * per]), static_cast<const void*>(&b[ib * per]),
                     per * sizeof(a[0])) == 0;
}

// Particle `from_i` of `from` and `to_i` of `to` agree in every field with bit Bit.
template <unsigned Bit>
void expect_same_fields(const ParticleStore& from, std::size_t from_i, const ParticleStore& to,
                        std::size_t to_i) {
  for_each_field_with<Bit>(to, [&](const auto& field, const auto& v) {
    EXPECT_TRUE(same_bytes(field.of(from), from_i, v, to_i, 1)) << field.name << " of particle " << from_i;
  });
  if constexpr (Bit == kMigrate) {
    EXPECT_TRUE(same_wall_history(from, from_i, to, to_i)) << "wall_history of particle " << from_i;
  }
}

// Particle i of s holds the initial value of every field without bit Bit that it has.
template <unsigned Bit>
void expect_initial_otherwise(const ParticleStore& s, std::size_t i) {
  for_each_field(s, [&](const auto& field, const auto& v) {
    using F = std::remove_cvref_t<decltype(field)>;
    if constexpr (!F::travels(Bit)) {
      if (F::extent != Extent::kAll && i >= s.n_owned()) return;
      const auto init = F::initial();
      EXPECT_EQ(std::memcmp(static_cast<const void*>(&v[i]), static_cast<const void*>(&init), sizeof(init)),
                0)
          << field.name << " of particle " << i;
    }
  });
  if (Bit == kMigrate || i >= s.n_owned()) return;
  for (int k = 0; k < s.n_walls; ++k) {
    EXPECT_TRUE(WallHistoryTable::is_zero(s.wall_history.get(i, k))) << "wall_history of particle " << i;
  }
}

}  // namespace

TEST(ParticleFields, MessagesCarryWhatTodaysExchangeCarries) {
  // The per-step halo: x, v, omega (3 x 3 doubles); summary.json's halo bytes use this figure.
  static_assert(kForwardBytesPerGhost == 3 * sizeof(Vec3));
  static_assert(kForwardBytesPerGhost == 72);
  // A new ghost: id, species, flags, radius, mass and the motion.
  static_assert(packed_bytes_per_particle<kGhostBuild>() == 8 + 4 + 1 + 8 + 8 + 72);
  // A migrating particle: the same plus its wall contacts.
  EXPECT_EQ(packed_bytes_per_particle<kMigrate>(3), packed_bytes_per_particle<kGhostBuild>() + 1 + 3 * 48);
  std::vector<std::string> ghost, forward, migrate, checkpoint;
  for_each_field([&](const auto& field) {
    using F = std::remove_cvref_t<decltype(field)>;
    if (F::travels(kGhostBuild)) ghost.push_back(field.name);
    if (F::travels(kGhostForward)) forward.push_back(field.name);
    if (F::travels(kMigrate)) migrate.push_back(field.name);
    if (F::travels(kCheckpoint)) checkpoint.push_back(field.name);
  });
  using L = std::vector<std::string>;
  EXPECT_EQ(ghost, (L{"id", "species", "flags", "radius", "mass", "position", "velocity", "omega"}));
  EXPECT_EQ(forward, (L{"position", "velocity", "omega"}));
  EXPECT_EQ(migrate,
            (L{"id", "species", "flags", "radius", "mass", "position", "velocity", "omega", "wall_touch"}));
  // Dataset names and order of particles/ in checkpoint format 4 (formats 1 to 3 also had wall_history
  // before wall_touch, which io/checkpoint still reads): never change them.
  EXPECT_EQ(checkpoint, (L{"id", "species", "flags", "radius", "mass", "position", "velocity", "omega",
                           "force", "torque", "position_at_build", "wall_touch"}));
}

TEST(ParticleFields, PackUnpackRoundTrips) {
  const int walls = 3;
  const ParticleStore a = filled_store(9, walls);
  const std::vector<std::int32_t> idx = {7, 0, 4, 4, 8};
  // Migration: the chosen particles become owned particles of another store.
  {
    std::vector<std::byte> buf(packed_bytes_per_particle<kMigrate>(walls) * idx.size());
    EXPECT_EQ(pack_fields<kMigrate>(a, idx.data(), idx.size(), buf.data()), buf.data() + buf.size());
    ParticleStore b = filled_store(2, walls);
    const std::size_t first = b.append_owned(idx.size());
    EXPECT_EQ(unpack_fields<kMigrate>(b, buf.data(), first, idx.size()), buf.data() + buf.size());
    ASSERT_EQ(b.n_owned(), 2 + idx.size());
    for (std::size_t k = 0; k < idx.size(); ++k) {
      expect_same_fields<kMigrate>(a, idx[k], b, first + k);
      expect_initial_otherwise<kMigrate>(b, first + k);
    }
  }
  // Halo build, then a forward of moved owners onto the same ghosts.
  {
    std::vector<std::byte> buf(packed_bytes_per_particle<kGhostBuild>() * idx.size());
    pack_fields<kGhostBuild>(a, idx.data(), idx.size(), buf.data());
    ParticleStore b = filled_store(4, walls);
    const std::size_t first = b.append_ghosts(idx.size());
    unpack_fields<kGhostBuild>(b, buf.data(), first, idx.size());
    EXPECT_EQ(b.n_owned(), 4u);
    EXPECT_EQ(b.wall_touch.size(), 4u) << "ghosts hold no owned-only field";
    for (std::size_t k = 0; k < idx.size(); ++k) {
      expect_same_fields<kGhostBuild>(a, idx[k], b, first + k);
      expect_initial_otherwise<kGhostBuild>(b, first + k);
    }
    ParticleStore moved = a;
    for (std::size_t i = 0; i < moved.size(); ++i) moved.x[i] *= 1.5, moved.v[i] *= -2, moved.w[i] *= 3;
    std::vector<std::byte> fw(kForwardBytesPerGhost * idx.size());
    EXPECT_EQ(pack_fields<kGhostForward>(moved, idx.data(), idx.size(), fw.data()), fw.data() + fw.size());
    unpack_fields<kGhostForward>(b, fw.data(), first, idx.size());
    for (std::size_t k = 0; k < idx.size(); ++k) {
      expect_same_fields<kGhostForward>(moved, idx[k], b, first + k);
      for_each_field_with<kGhostBuild>(b, [&](const auto& field, const auto& v) {
        if constexpr (std::remove_cvref_t<decltype(field)>::fixed_between_builds) {
          EXPECT_TRUE(same_bytes(field.of(a), idx[k], v, first + k, 1)) << field.name << " is not forwarded";
        }
      });
    }
  }
}

TEST(ParticleFields, StoreBookkeepingFollowsTheDeclaration) {
  const int walls = 2;
  ParticleStore s = filled_store(6, walls);
  const ParticleStore before = s;
  const std::size_t g = s.add_ghost(3, ImageCode{{0, 1, 0, 0}});
  expect_same_fields<kGhostBuild>(before, 3, s, g);
  EXPECT_EQ(s.image_of[g], 3);
  s.clear_ghosts();
  s.permute_owned({5, 4, 3, 2, 1, 0});
  for (std::size_t k = 0; k < 6; ++k) {
    for_each_field(s, [&](const auto& field, const auto& v) {
      EXPECT_TRUE(same_bytes(field.of(before), 5 - k, v, k, 1)) << field.name;
    });
    EXPECT_TRUE(same_wall_history(before, 5 - k, s, k)) << "wall_history";
  }
  s.remove_owned({0, 2});
  ASSERT_EQ(s.n_owned(), 4u);
  const std::size_t kept[] = {4, 2, 1, 0};  // of `before`
  for (std::size_t k = 0; k < 4; ++k) {
    for_each_field(s, [&](const auto& field, const auto& v) {
      EXPECT_EQ(v.size(), 4u) << field.name;
      EXPECT_TRUE(same_bytes(field.of(before), kept[k], v, k, 1)) << field.name;
    });
    EXPECT_TRUE(same_wall_history(before, kept[k], s, k)) << "wall_history";
  }
  EXPECT_EQ(s.wall_history.size(), 4u);
  EXPECT_EQ(s.wall_history.blocks(), 2u) << "grains without wall contacts (before's 1 and 4) hold no block";
}

TEST(WallHistoryTable, HoldsOnlyGrainsWithAHistory) {
  WallHistoryTable t;
  t.reset(3, 5);
  EXPECT_EQ(t.blocks(), 0u);
  EXPECT_TRUE(WallHistoryTable::is_zero(t.get(2, 1)));
  t.at(1, 2).xi = Vec3(1, 2, 3);
  t.at(3, 0).Mh = Vec3(-0.0, 0, 0);  // a sign is a bit: kept
  t.at(4, 1).xi = Vec3(5, 0, 0);
  t.clear(4, 1);                  // separated: the block goes at the next select
  t.set(0, 0, ContactHistory{});  // a zero history makes no block
  EXPECT_EQ(t.blocks(), 3u);
  t.select({4, 3, 1, 0});
  EXPECT_EQ(t.size(), 4u);
  EXPECT_EQ(t.blocks(), 2u);
  EXPECT_EQ(t.get(2, 2).xi, Vec3(1, 2, 3));
  EXPECT_TRUE(std::signbit(t.get(1, 0).Mh[0]));
  EXPECT_TRUE(WallHistoryTable::is_zero(t.get(0, 1)) && WallHistoryTable::is_zero(t.get(3, 0)));
  std::vector<std::pair<std::size_t, int>> held;
  t.for_each_held([&](std::size_t i, int k, const ContactHistory&) { held.emplace_back(i, k); });
  EXPECT_EQ(held, (std::vector<std::pair<std::size_t, int>>{{1, 0}, {2, 2}}));
}

namespace {

constexpr double kR = 1.25e-3;

// 60 jostling grains against three walls, periodic in y, with a frozen mover: histories of every kind.
Simulation make_bed() {
  SimulationSettings st = test::open_box(0.03, 1e-6, {"xlo", "xhi", "zlo"});
  st.domain.hi = Vec3(0.012, 0.008, 0.03);
  st.domain.periodic = {false, true, false};
  st.gravity = Vec3(0, 0, -9.81);
  st.skin = 0.5 * kR;
  Simulation sim(st, MaterialTable({test::base_species()}, InteractionParams{}));
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> jitter(-5e-5, 5e-5), vel(-0.4, 0.4);
  std::int64_t id = 1;
  for (int k = 0; k < 5; ++k)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 4; ++i) {
        const Vec3 x((i + 0.5) * 0.003 + jitter(rng), std::fmod((j + 0.5) * 0.0027 + 0.0012, 0.008),
                     0.0013 + k * 0.0026 + jitter(rng));
        sim.add_particle(id++, 0, kR, 2500, x, Vec3(vel(rng), vel(rng), vel(rng)));
      }
  sim.add_particle(id, 0, kR, 2500, Vec3(0.0013, 0.004, 0.0004), Vec3(0.5, 0, 0), Vec3::Zero(), true);
  return sim;
}

void expect_same_checkpoint_fields(const RestartState& a, const RestartState& b) {
  ASSERT_EQ(a.size(), b.size());
  for_each_field_with<kCheckpoint>(a, [&](const auto& field, const auto& v) {
    const auto& w = field.of(b);
    ASSERT_EQ(v.size(), w.size()) << field.name;
    EXPECT_TRUE(v.empty() || std::memcmp(static_cast<const void*>(v.data()),
                                         static_cast<const void*>(w.data()), v.size() * sizeof(v[0])) == 0)
        << field.name;
  });
  ASSERT_EQ(a.wall_history.size(), b.wall_history.size());
  for (std::size_t i = 0; i < a.size(); ++i)
    EXPECT_TRUE(same_wall_history(a, i, b, i)) << "wall_history " << i;
}

}  // namespace

TEST(ParticleFields, CaptureRestoreKeepsEveryCheckpointedField) {
  Simulation a = make_bed();
  // On, past 400 steps, to a step where grains touch walls (a wall history in the capture).
  const auto touching = [&] {
    const auto& t = a.store().wall_touch;
    return std::count_if(t.begin(), t.end(), [](std::uint8_t b) { return b != 0; });
  };
  for (int k = 0; k < 400 || (touching() < 3 && k < 20000); ++k) a.step();
  const RestartState st = a.capture();
  ASSERT_GT(st.size(), 0u);
  EXPECT_EQ(st.wall_history.size(), st.size());
  EXPECT_GT(st.wall_history.blocks(), 0u) << "the bed touches its walls";
  EXPECT_LT(st.wall_history.blocks(), st.size()) << "not every grain touches a wall";
  EXPECT_TRUE(st.image_of.empty() && st.img.empty()) << "fields that never leave a rank are not captured";
  Simulation fresh(a.settings(), MaterialTable({test::base_species()}, InteractionParams{}));
  fresh.restore(st);
  expect_same_checkpoint_fields(st, fresh.capture());
  for (int k = 0; k < 200; ++k) a.step(), fresh.step();
  expect_same_checkpoint_fields(a.capture(), fresh.capture());
}
