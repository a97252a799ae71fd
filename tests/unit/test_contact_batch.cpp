// The batched (SIMD) pair kernel against the scalar contact law it restates, lane by lane: touching,
// sliding, rolling-capped, frozen, separated and padded lanes, one and two species, every pass kind.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "physics/contact_batch.h"
#include "physics/contact_law.h"
#include "support/base_case.h"

using namespace sid;

namespace {

struct Lane {
  Vec3 d, v, wi, wj;
  double Ri, Rj, mi, mj;
  bool fi, fj;
  ContactHistory h;
  PairConstants pc;
};

// A random pair near contact; about one in six apart, some with springs beyond the Coulomb or rolling cap.
Lane random_lane(std::mt19937_64& rng, const PairConstants& pc) {
  std::uniform_real_distribution<double> u(-1.0, 1.0), pos(0.0, 1.0);
  Lane L;
  L.Ri = 1.0e-3 * (1.0 + 0.5 * pos(rng));
  L.Rj = 1.0e-3 * (1.0 + 0.5 * pos(rng));
  L.mi = 2500.0 * 4.0 / 3.0 * M_PI * L.Ri * L.Ri * L.Ri;
  L.mj = 2500.0 * 4.0 / 3.0 * M_PI * L.Rj * L.Rj * L.Rj;
  const Vec3 dir = Vec3(u(rng), u(rng), u(rng)).normalized();
  const double overlap = (L.Ri + L.Rj) * (0.03 * pos(rng) - 0.005);  // negative: apart
  L.d = dir * (L.Ri + L.Rj - overlap);
  L.v = Vec3(u(rng), u(rng), u(rng));
  L.wi = 200.0 * Vec3(u(rng), u(rng), u(rng));
  L.wj = 200.0 * Vec3(u(rng), u(rng), u(rng));
  L.fi = pos(rng) < 0.1;
  L.fj = !L.fi && pos(rng) < 0.1;
  // Springs from none to well past the caps.
  const double scale = std::pow(10.0, -9.0 + 5.0 * pos(rng));
  L.h.xi = scale * Vec3(u(rng), u(rng), u(rng));
  L.h.Mh = 1e3 * scale * Vec3(u(rng), u(rng), u(rng));
  L.pc = pc;
  return L;
}

void load(PairBatch& b, int l, const Lane& L) {
  b.dx[l] = L.d[0], b.dy[l] = L.d[1], b.dz[l] = L.d[2];
  b.vx[l] = L.v[0], b.vy[l] = L.v[1], b.vz[l] = L.v[2];
  b.wix[l] = L.wi[0], b.wiy[l] = L.wi[1], b.wiz[l] = L.wi[2];
  b.wjx[l] = L.wj[0], b.wjy[l] = L.wj[1], b.wjz[l] = L.wj[2];
  b.Ri[l] = L.Ri, b.Rj[l] = L.Rj, b.mi[l] = L.mi, b.mj[l] = L.mj;
  b.frozen_i[l] = L.fi, b.frozen_j[l] = L.fj;
  b.xi0[l] = L.h.xi[0], b.xi1[l] = L.h.xi[1], b.xi2[l] = L.h.xi[2];
  b.mh0[l] = L.h.Mh[0], b.mh1[l] = L.h.Mh[1], b.mh2[l] = L.h.Mh[2];
  b.set_constants(l, L.pc);
}

void expect_close(const Vec3& batch, const Vec3& scalar, const char* what, int lane) {
  const double tol = 1e-13 * std::max(scalar.norm(), 1e-300) + 1e-300;
  EXPECT_LE((batch - scalar).norm(), tol)
      << what << " lane " << lane << ": " << batch.transpose() << " vs " << scalar.transpose();
}

template <bool kUniform, bool kUpdate, bool kTorsion>
void check(const std::vector<PairConstants>& materials, std::uint64_t seed, int* sliding, int* capped,
           int* touching) {
  std::mt19937_64 rng(seed);
  const double dt = 1e-6;
  for (int round = 0; round < 200; ++round) {
    PairBatch b;
    Lane lanes[kPairBatch];
    const int used = round % 3 == 0 ? 5 + round % 20 : kPairBatch;  // partly filled batches are padded
    for (int l = 0; l < used; ++l) {
      lanes[l] = random_lane(rng, materials[kUniform ? 0 : rng() % materials.size()]);
      load(b, l, lanes[l]);
    }
    b.pad(used);
    pair_contacts<kUniform, kUpdate, kTorsion>(b, materials[0], dt);
    for (int l = used; l < kPairBatch; ++l) EXPECT_EQ(b.touch[l], 0) << "padded lane " << l;
    for (int l = 0; l < used; ++l) {
      const Lane& L = lanes[l];
      ContactHistory h = L.h;
      ContactOutput out;
      const bool touch = pair_contact_state(L.d, L.v, L.wi, L.Ri, L.mi, L.fi, Vec3::Zero(), Vec3::Zero(),
                                            L.wj, L.Rj, L.mj, L.fj, L.pc, kTorsion, dt, h, out, kUpdate);
      ASSERT_EQ(b.touch[l] != 0, touch) << "lane " << l;
      if (!touch) continue;  // the caller keeps the history of a pair that does not touch
      const Vec3 xi(b.xi0[l], b.xi1[l], b.xi2[l]), Mh(b.mh0[l], b.mh1[l], b.mh2[l]);
      expect_close(xi, h.xi, "xi", l);
      expect_close(Mh, h.Mh, "Mh", l);
      ++*touching;
      expect_close(Vec3(b.fx[l], b.fy[l], b.fz[l]), out.force_i, "force_i", l);
      expect_close(Vec3(b.tix[l], b.tiy[l], b.tiz[l]), out.torque_i, "torque_i", l);
      expect_close(Vec3(b.tjx[l], b.tjy[l], b.tjz[l]), out.torque_j, "torque_j", l);
      EXPECT_NEAR(b.normal_force[l], out.normal_force, 1e-13 * std::fabs(out.normal_force));
      EXPECT_EQ(b.overlap[l], out.overlap);
      // Which branches the lanes took: the test must exercise the caps.
      const double Fn = std::fabs(out.normal_force);
      const double kt = 8.0 * L.pc.G_eff * std::sqrt(L.Ri * L.Rj / (L.Ri + L.Rj) * out.overlap);
      *sliding += kt * h.xi.norm() >= L.pc.friction * Fn * (1 - 1e-12);
      const double mmax = Fn * L.pc.rolling_friction * (L.Ri * L.Rj / (L.Ri + L.Rj));
      *capped += kUpdate && std::fabs(h.Mh.norm() - mmax) <= 1e-9 * mmax;
    }
  }
}

std::vector<PairConstants> two_species() {
  InteractionParams ip;  // the paper's base interaction: mu 1, mu_r 0.8, eta_r 2, k_c 1 kPa
  ip.restitution = 0.5;
  Species soft = test::base_species(), stiff = test::base_species();
  stiff.name = "stiff";
  stiff.youngs_modulus = 50e6;
  stiff.poisson_ratio = 0.3;
  MaterialTable mt({soft, stiff}, ip);
  return {mt.pair(0, 0), mt.pair(0, 1), mt.pair(1, 1)};
}

}  // namespace

TEST(ContactBatch, MatchesScalarLawOneSpecies) {
  const std::vector<PairConstants> one = {two_species()[0]};
  int sliding = 0, capped = 0, touching = 0;
  check<true, true, true>(one, 1, &sliding, &capped, &touching);
  check<true, true, false>(one, 2, &sliding, &capped, &touching);
  check<true, false, true>(one, 3, &sliding, &capped, &touching);
  EXPECT_GT(sliding, 100);
  EXPECT_LT(sliding, touching - 100);  // and sticking ones
  EXPECT_GT(capped, 100);
  std::printf("touching lanes %d: sliding %d, rolling capped %d\n", touching, sliding, capped);
}

TEST(ContactBatch, MatchesScalarLawMixedSpecies) {
  int sliding = 0, capped = 0, touching = 0;
  check<false, true, true>(two_species(), 4, &sliding, &capped, &touching);
  check<false, false, false>(two_species(), 5, &sliding, &capped, &touching);
  EXPECT_GT(sliding, 100);
  EXPECT_LT(sliding, touching - 100);  // and sticking ones
  EXPECT_GT(capped, 100);
}

TEST(ContactBatch, NoCohesionGivesThePlainHertzForce) {
  InteractionParams ip;
  ip.restitution = 0.5;
  ip.cohesion_energy_density = 0.0;
  MaterialTable mt({test::base_species()}, ip);
  int sliding = 0, capped = 0, touching = 0;
  check<true, true, true>({mt.pair(0, 0)}, 7, &sliding, &capped, &touching);
}
