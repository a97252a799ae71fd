// Elastic gas in a fully periodic box (PHYSICS.md section 4, conservation check): 1000 frictionless base
// spheres, e = 1, no gravity, cohesion or rolling resistance. Kinetic + Hertz elastic energy and total
// momentum must be conserved by the integrator, the Verlet-list rebuilds and the periodic images.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>

#include "engine/generators.h"
#include "sensors/diagnostics.h"
#include "support/base_case.h"

using namespace sid;

namespace {

constexpr int kCount = 1000;
constexpr double kR = 1.25e-3;
constexpr double kSpeed = 1.0;  // m/s, every particle before the momentum correction
// Volume fraction 0.3 (random sequential addition, well below its 0.38 jamming limit): each sphere collides
// about once in the run, so several hundred contacts open and close.
constexpr double kPhi = 0.3;
// Relative speeds stay near 2 kSpeed, whose Hertz contact time is 2.99e-4 s; dt = 1.5e-7 is tau/2000 there
// (and smaller fractions for slower pairs). Velocity Verlet's energy error inside a contact is ~(pi dt/tau)^2
// of that contact's energy, a few 1e-9 of the gas total over all simultaneous contacts.
constexpr double kDt = 1.5e-7;
constexpr int kSteps = 10000;

}  // namespace

TEST(ElasticGas, EnergyAndMomentumConservedInPeriodicBox) {
  const auto t0 = std::chrono::steady_clock::now();
  const double L = std::cbrt(kCount * 4.0 / 3.0 * M_PI * kR * kR * kR / kPhi);
  SimulationSettings s;
  s.domain.lo = Vec3::Zero();
  s.domain.hi = Vec3::Constant(L);
  s.domain.periodic = {true, true, true};
  s.walls = {};
  s.gravity = Vec3::Zero();
  s.dt = kDt;
  s.skin = 0.5 * kR;
  s.lost = LostPolicy::kError;
  Simulation sim(s, MaterialTable({test::base_species()}, test::bare_interaction(1.0)));

  GeneratorSpec g;
  g.pattern = "random";
  g.count = kCount;
  // Centres at least R inside every face, so no pair overlaps through a periodic image either.
  g.region = {0, L, 0, L, 0, L};
  g.seed = 20240611;
  ASSERT_EQ(generate_particles(sim, g), kCount);

  // Isotropic random directions at fixed speed, then the mean removed (equal masses): zero total momentum.
  ParticleStore& st = sim.store();
  std::mt19937_64 rng(7);
  std::normal_distribution<double> gauss(0.0, 1.0);
  Vec3 mean = Vec3::Zero();
  for (std::size_t i = 0; i < st.n_owned(); ++i) {
    Vec3 d(gauss(rng), gauss(rng), gauss(rng));
    st.v[i] = kSpeed * d.normalized();
    mean += st.v[i];
  }
  mean /= static_cast<double>(st.n_owned());
  for (std::size_t i = 0; i < st.n_owned(); ++i) st.v[i] -= mean;
  std::vector<Vec3> v_start(kCount + 1);
  for (std::size_t i = 0; i < st.n_owned(); ++i) v_start[st.id[i]] = st.v[i];

  sim.setup();
  const EnergyReport e0 = energy_report(sim);
  ASSERT_EQ(e0.elastic, 0.0);  // non-overlapping start
  double sum_mv = 0;
  for (std::size_t i = 0; i < st.n_owned(); ++i) sum_mv += st.mass[i] * st.v[i].norm();

  double max_de = 0, max_dp = 0, max_elastic = 0;
  std::size_t max_contacts = 0;
  for (int k = 1; k <= kSteps; ++k) {
    sim.step();
    max_contacts = std::max(max_contacts, sim.counters().last.contacts);
    if (k % 10 == 0) {
      const EnergyReport e = energy_report(sim);
      max_de = std::max(max_de, std::fabs(e.total() - e0.total()) / e0.total());
      max_dp = std::max(max_dp, (e.momentum - e0.momentum).norm());
      max_elastic = std::max(max_elastic, e.elastic);
    }
  }
  // The test is only meaningful if most spheres actually collided.
  int collided = 0;
  for (std::size_t i = 0; i < sim.store().n_owned(); ++i)
    if ((sim.store().v[i] - v_start[sim.store().id[i]]).norm() > 1e-2 * kSpeed) ++collided;
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("elastic gas: L=%.4e m, %d/%d collided, max contacts %zu, max elastic/E %.2e, rebuilds %llu\n",
              L, collided, kCount, max_contacts, max_elastic / e0.total(),
              static_cast<unsigned long long>(sim.counters().rebuilds));
  std::printf("elastic gas: max |dE|/E = %.3e, max |dP| = %.3e (sum m|v| = %.3e), %.1f s\n", max_de, max_dp,
              sum_mv, secs);
  EXPECT_EQ(sim.store().n_owned(), static_cast<std::size_t>(kCount));
  EXPECT_GT(collided, kCount / 2);
  EXPECT_GT(max_elastic, 1e-3 * e0.total());  // contacts carried real elastic energy while sampled
  EXPECT_LT(max_de, 1e-6);
  EXPECT_LT(max_dp, 1e-12 * sum_mv);
}
