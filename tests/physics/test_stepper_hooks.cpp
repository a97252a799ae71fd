// The stepper's hook points (issue 10): contact observers see every contact of the force pass without a
// second evaluation, drivers act before the force pass, end-of-step hooks see the finished step, and none of
// it changes a bit of the trajectory. Checked on a jostling random bed with walls, a periodic seam, cohesion,
// rolling resistance and a frozen mover.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>
#include <set>

#include "engine/simulation.h"
#include "support/base_case.h"

using namespace sid;

namespace {

constexpr double kR = 1.25e-3;

// 120 grains on a jittered lattice in a 24 x 8 x 30 mm box (periodic in y, walls xlo xhi zlo), random
// velocities, a frozen mover sliding along the floor.
Simulation make_bed() {
  SimulationSettings st = test::open_box(0.03, 1e-6, {"xlo", "xhi", "zlo"});
  st.domain.hi = Vec3(0.024, 0.008, 0.03);
  st.domain.periodic = {false, true, false};
  st.gravity = Vec3(0, 0, -9.81);
  st.skin = 0.5 * kR;
  Simulation sim(st, MaterialTable({test::base_species()}, InteractionParams{}));
  const std::int64_t id = test::add_jittered_lattice(sim, 7, false);
  sim.add_particle(id, 0, kR, 2500, Vec3(0.0013, 0.004, 0.0004), Vec3(0.5, 0, 0), Vec3::Zero(), true);
  return sim;
}

}  // namespace

TEST(StepperHooks, ObserversSeeEveryContactOfThePass) {
  Simulation sim = make_bed();
  int observed = 0;
  sim.add_contact_observer(5, [&](const Simulation& s, const std::vector<ContactRecord>& contacts) {
    ++observed;
    EXPECT_EQ(s.counters().step % 5, 4u) << "observers run inside the step that completes a multiple of 5";
    const ParticleStore& p = s.store();
    // Each side of a record belongs to the particle it names when that one is owned (a contact seen through
    // a periodic image is recorded once per owned side): the sums must rebuild the force pass exactly.
    std::vector<Vec3> sum(p.n_owned(), Vec3::Zero());
    std::set<std::pair<std::int64_t, std::int64_t>> pairs;
    int walls = 0;
    for (const ContactRecord& c : contacts) {
      EXPECT_GT(c.overlap, 0.0);
      if (static_cast<std::size_t>(c.i) < p.n_owned()) sum[c.i] += c.force_i;
      if (c.j < 0) {
        ++walls;
        continue;
      }
      if (static_cast<std::size_t>(c.j) < p.n_owned()) sum[c.j] -= c.force_i;
      EXPECT_LT(p.id[c.i], p.id[c.j]) << "records are oriented from the lower id";
      EXPECT_NEAR(c.branch.norm(), p.radius[c.i] + p.radius[c.j] - c.overlap, 1e-15);
      pairs.insert({p.id[c.i], p.id[c.j]});
    }
    for (std::size_t i = 0; i < p.n_owned(); ++i) {
      if (p.frozen(i)) continue;
      const Vec3 contact = p.f[i] - p.mass[i] * s.settings().gravity;
      EXPECT_LT((sum[i] - contact).norm(), 1e-12 * (1e-3 + contact.norm())) << "particle " << p.id[i];
    }
    // Brute force over all owned pairs at the minimum image: the same touching pairs.
    std::set<std::pair<std::int64_t, std::int64_t>> brute;
    const double W = s.settings().domain.length(1);
    for (std::size_t a = 0; a < p.n_owned(); ++a)
      for (std::size_t b = 0; b < p.n_owned(); ++b) {
        if (p.id[a] >= p.id[b] || (p.frozen(a) && p.frozen(b))) continue;
        Vec3 d = p.x[a] - p.x[b];
        d[1] -= W * std::round(d[1] / W);
        if (d.norm() < p.radius[a] + p.radius[b]) brute.insert({p.id[a], p.id[b]});
      }
    EXPECT_EQ(pairs, brute);
    int brute_walls = 0;
    for (std::size_t a = 0; a < p.n_owned(); ++a)
      if (!p.frozen(a))
        for (const PlaneWall& w : s.walls()) brute_walls += (p.x[a] - w.point).dot(w.normal) < p.radius[a];
    EXPECT_EQ(walls, brute_walls);
  });
  sim.setup();
  sim.run(400);
  EXPECT_EQ(observed, 80);
}

TEST(StepperHooks, HooksChangeNoBitAndRunInOrder) {
  Simulation plain = make_bed();
  plain.setup();
  plain.run(600);

  Simulation hooked = make_bed();
  std::uint64_t before = 0, after = 0, contacts_seen = 0;
  hooked.add_before_force([&](Simulation& s) {
    EXPECT_EQ(s.counters().step, before) << "before the step is counted";
    ++before;
  });
  hooked.add_after_step([&](const Simulation& s) {
    ++after;
    EXPECT_EQ(s.counters().step, after);
  });
  hooked.add_contact_observer(
      1, [&](const Simulation&, const std::vector<ContactRecord>& c) { contacts_seen += c.size(); });
  hooked.setup();
  hooked.run(600);
  EXPECT_EQ(before, 600u);
  EXPECT_EQ(after, 600u);
  EXPECT_GT(contacts_seen, 600u * 10);  // the bed jostles: about 20 contacts per step
  std::map<std::int64_t, Vec3> xa, xb;
  for (std::size_t i = 0; i < plain.store().n_owned(); ++i) xa[plain.store().id[i]] = plain.store().x[i];
  for (std::size_t i = 0; i < hooked.store().n_owned(); ++i) xb[hooked.store().id[i]] = hooked.store().x[i];
  ASSERT_EQ(xa.size(), xb.size());
  for (const auto& [id, x] : xa) EXPECT_EQ(x, xb[id]) << "particle " << id;

  // The timers cover the run: the phases that always work are non-zero, and they sum to their total.
  const PhaseTimers& tm = hooked.timers();
  EXPECT_GT(tm.seconds[static_cast<int>(Phase::kPairForces)], 0.0);
  EXPECT_GT(tm.seconds[static_cast<int>(Phase::kKickDrift)], 0.0);
  EXPECT_GT(tm.seconds[static_cast<int>(Phase::kObservers)], 0.0);
  EXPECT_GT(tm.total(), 0.0);
  EXPECT_NE(tm.top(3).find("%"), std::string::npos);
}

// Simulation::contacts_now (measurements between steps, e.g. prepare's contact stress) evaluates on scratch
// copies: asking twice gives the same bits, and a run that asks changes no bit of the trajectory.
TEST(StepperHooks, ContactsNowChangesNothing) {
  Simulation plain = make_bed();
  plain.setup();
  plain.run(600);

  Simulation probed = make_bed();
  std::size_t seen = 0;
  probed.add_after_step([&](const Simulation& s) {
    if (s.counters().step % 25 != 0) return;
    const std::vector<ContactRecord> a = s.contacts_now(), b = s.contacts_now();
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t k = 0; k < a.size(); ++k) {
      EXPECT_EQ(a[k].i, b[k].i);
      EXPECT_EQ(a[k].j, b[k].j);
      EXPECT_EQ(a[k].force_i, b[k].force_i);
    }
    seen += a.size();
  });
  probed.setup();
  probed.run(600);
  EXPECT_GT(seen, 24u * 10);
  std::map<std::int64_t, std::size_t> where;
  for (std::size_t i = 0; i < probed.store().n_owned(); ++i) where[probed.store().id[i]] = i;
  const ParticleStore &p = plain.store(), &q = probed.store();
  ASSERT_EQ(p.n_owned(), q.n_owned());
  for (std::size_t i = 0; i < p.n_owned(); ++i) {
    const std::size_t k = where.at(p.id[i]);
    EXPECT_EQ(p.x[i], q.x[k]) << "particle " << p.id[i];
    EXPECT_EQ(p.v[i], q.v[k]) << "particle " << p.id[i];
    EXPECT_EQ(p.w[i], q.w[k]) << "particle " << p.id[i];
  }
  EXPECT_EQ(plain.counters().stale_springs, probed.counters().stale_springs);
}

// The worked example of docs/design.md ("Where the next features plug in"), checked against a brute-force
// count of touching partners at the observed steps.
TEST(StepperHooks, DesignDocExampleMeanCoordination) {
  Simulation sim = make_bed();
  std::vector<double> z_sum;
  sim.add_contact_observer(100, [&](const Simulation& s, const std::vector<ContactRecord>& contacts) {
    const ParticleStore& p = s.store();
    double local[2] = {0, 0};  // partner count, free grains
    for (const ContactRecord& c : contacts) {
      if (c.j < 0) continue;  // walls are not partners
      if (static_cast<std::size_t>(c.i) < p.n_owned() && !p.frozen(c.i)) local[0] += 1;
      if (static_cast<std::size_t>(c.j) < p.n_owned() && !p.frozen(c.j)) local[0] += 1;
    }
    for (std::size_t i = 0; i < p.n_owned(); ++i) local[1] += !p.frozen(i);
    s.exchange().comm().exact_sum(std::span<double>(local, 2), 1.0);  // counts: exact on any rank count
    z_sum.push_back(local[0] / local[1]);
  });
  std::vector<double> brute;
  sim.add_after_step([&](const Simulation& s) {
    if (s.counters().step % 100 != 0) return;
    const ParticleStore& p = s.store();
    const double W = s.settings().domain.length(1);
    double partners = 0, free = 0;
    for (std::size_t a = 0; a < p.n_owned(); ++a) {
      if (p.frozen(a)) continue;
      ++free;
      for (std::size_t b = 0; b < p.n_owned(); ++b) {
        if (a == b) continue;
        // positions after the second half kick are those of the force pass (the kick changes v only)
        Vec3 d = p.x[a] - p.x[b];
        d[1] -= W * std::round(d[1] / W);
        partners += d.norm() < p.radius[a] + p.radius[b];
      }
    }
    brute.push_back(partners / free);
  });
  sim.setup();
  sim.run(1000);
  ASSERT_EQ(z_sum.size(), 10u);
  EXPECT_EQ(z_sum, brute);
  EXPECT_GT(z_sum.back(), 0.1);  // the bed jostles loosely: grains touch now and then
}
