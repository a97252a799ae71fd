// The force pass's candidate scan places a partner seen through a periodic image in the row grain's frame,
// while the contact law places it in the lower-id grain's (issue 13). The scan is only a filter: it must keep
// every pair the law counts as touching. Pairs straddling the periodic seam at separations within 1e-13..1e-8
// of touching, in boxes near the origin and far from it (where the fallback keeps every image pair), must
// give exactly the contacts that the law computes for the same positions.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "engine/simulation.h"
#include "physics/contact_law.h"
#include "support/base_case.h"

using namespace sid;

namespace {

constexpr double kR = 1.25e-3;

struct Trial {
  Vec3 x1, x2;
};

// Two grains across the y seam of a box starting at y0: grain 2 sits one separation s from grain 1 along a
// random direction that crosses the seam, wrapped back into the box.
Trial seam_pair(std::mt19937_64& rng, double y0, double width, double s) {
  std::uniform_real_distribution<double> u(-0.5, 0.5), near(0.05, 0.6);
  Vec3 n(u(rng), -1, u(rng));  // |n_y| > 0.8: grain 2 lands well below the seam
  n.normalize();
  Trial t;
  t.x1 = Vec3(0.01, y0 + near(rng) * kR, 0.01);
  t.x2 = t.x1 + s * n;
  t.x2[1] += width;  // below the seam: wrapped to the top of the box
  return t;
}

// The contact law's verdict for the pair as the force pass forms it: grain 1 (lower id) with grain 2 placed
// at its image one period (the box's length, hi - lo as it rounds) down.
bool law_touches(const Trial& t, const Domain& d) {
  Vec3 x2 = t.x2;
  x2[1] += -1 * d.length(1);
  const double m = 2500 * 4.0 / 3.0 * M_PI * kR * kR * kR;
  const MaterialTable mt({test::base_species()}, InteractionParams{});
  ContactHistory h;
  ContactOutput out;
  return pair_contact_state(t.x1, Vec3::Zero(), Vec3::Zero(), kR, m, false, x2, Vec3::Zero(), Vec3::Zero(),
                            kR, m, false, mt.pair(0, 0), mt.interaction().torsion, 1e-7, h, out, true);
}

// Touching pairs counted by the force pass over `trials` random seam pairs in a box whose y starts at y0,
// against the law's count; returns how many touched.
int check_seam_pairs(double y0, int trials) {
  constexpr double width = 0.008;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> log_gap(-13, -8), side(0, 1);
  int touched = 0;
  for (int n = 0; n < trials; ++n) {
    const double gap = std::pow(10.0, log_gap(rng)) * (side(rng) < 0.5 ? -1 : 1);
    const Trial t = seam_pair(rng, y0, width, 2 * kR * (1 + gap));
    SimulationSettings st = test::open_box(0.03, 1e-7);
    st.domain.lo = Vec3(0, y0, 0);
    st.domain.hi = Vec3(0.02, y0 + width, 0.02);
    st.domain.periodic = {false, true, false};
    Simulation sim(st, MaterialTable({test::base_species()}, InteractionParams{}));
    sim.add_particle(1, 0, kR, 2500, t.x1, Vec3::Zero());
    sim.add_particle(2, 0, kR, 2500, t.x2, Vec3::Zero());
    sim.setup();
    const bool expected = law_touches(t, st.domain);
    touched += expected;
    // Counted once, but computed by both copies of the pair (one per owned grain: each grain gets its force).
    EXPECT_EQ(sim.counters().last.contacts, expected ? 1u : 0u)
        << "box at y0 = " << y0 << ", separation 2R (1 + " << gap << ")";
    EXPECT_EQ(sim.contacts_now().size(), expected ? 2u : 0u)
        << "box at y0 = " << y0 << ", separation 2R (1 + " << gap << ")";
  }
  return touched;
}

}  // namespace

TEST(PairScanImages, KeepsEveryTouchingPairAcrossTheSeam) {
  const int touched = check_seam_pairs(0.0, 400);
  EXPECT_GT(touched, 100);  // both sides of touching are sampled
  EXPECT_LT(touched, 300);
}

// The two frames round alike while both grains' coordinates lie in one binade, so the boxes below straddle a
// power of two: there they differ by up to an ulp of the coordinates.
TEST(PairScanImages, KeepsThemInABoxFarFromTheOrigin) {
  // At y ~ 1 km the frames differ by up to ~1e-10 of the touching distance squared: inside the scan's margin.
  const int touched = check_seam_pairs(1024.0 - 0.004, 400);
  EXPECT_GT(touched, 100);
  EXPECT_LT(touched, 300);
}

TEST(PairScanImages, KeepsThemWhereTheMarginWouldNotCover) {
  // At y ~ 130 km the margin would not cover the rounding: every image pair is kept for the law to decide.
  const int touched = check_seam_pairs(131072.0 - 0.004, 400);
  EXPECT_GT(touched, 100);
  EXPECT_LT(touched, 300);
}
