// Overburden and initial overlap (paper eqs. 3-4), SJKR area terms, and the cohesive static overlap
// against PHYSICS.md V1 and the settled-column table V8.
#include <gtest/gtest.h>

#include <cmath>

#include "theory/material_relations.h"
#include "theory/overlap_depth.h"

using namespace sid::theory;

namespace {
constexpr double kR = 1.25e-3, kE = 5e6, kNu = 0.2, kRho = 2500, kG = 1.625;
}

TEST(TheoryOverlap, OverburdenIsEq3) {
  // rho phi z pi R^2 g at z = 160 R, phi = 0.62.
  const double z = 0.2;
  EXPECT_NEAR(overburden_force(kRho, 0.62, z, kR, kG), 2500 * 0.62 * 0.2 * M_PI * kR * kR * 1.625, 1e-15);
  EXPECT_EQ(overburden_force(kRho, 0.62, 0.0, kR, kG), 0.0);
}

// Eq. 4 as printed is the Hertz overlap of two identical spheres, F0 = k delta0^{3/2} (PHYSICS.md V8).
TEST(TheoryOverlap, PaperEq4IsTheHertzOverlap) {
  const double k = pair_hertz_stiffness(kE, kNu, kR);
  for (double f : {1e-6, 3.3e-4, 0.01, 2.0}) {
    const double d = paper_initial_overlap(kE, kNu, kR, f);
    EXPECT_NEAR(d, hertz_overlap(f, k), 1e-12 * d);
    EXPECT_NEAR(k * std::pow(d, 1.5), f, 1e-12 * f);
  }
  // delta0 ~ E^{-2/3} R^{-1/3} F0^{2/3}.
  EXPECT_NEAR(paper_initial_overlap(8 * kE, kNu, kR, 1e-3) / paper_initial_overlap(kE, kNu, kR, 1e-3), 0.25,
              1e-12);
}

// V8: a vertical stack, j spheres above a pair contact: F0 = j m g. Paper eq. (k_c = 0) and the cohesive
// solve k delta^{3/2} - k_c pi (R delta - delta^2/4) = j m g (k_c = 1 kPa); floor contact with 40 above, R* =
// R.
TEST(TheoryOverlap, SettledColumnTableV8) {
  const double m = particle_mass(kR, kRho), k = pair_hertz_stiffness(kE, kNu, kR);
  const double kw = hertz_stiffness(effective_modulus(kE, kNu), kR);
  struct Row {
    int j;
    double no_cohesion_um, cohesion_um;
  };
  for (const Row& r : {Row{1, 0.52728, 0.54988}, Row{2, 0.83701, 0.86529}, Row{3, 1.09679, 1.12906},
                       Row{5, 1.54178, 1.57991}, Row{10, 2.44743, 2.49527}, Row{20, 3.88505, 3.94513},
                       Row{30, 5.09085, 5.15952}, Row{39, 6.06391, 6.13877}}) {
    const double f = r.j * m * kG;
    EXPECT_NEAR(paper_initial_overlap(kE, kNu, kR, f) * 1e6, r.no_cohesion_um, 5e-6) << "j " << r.j;
    EXPECT_NEAR(cohesive_pair_overlap(f, k, 0.0, kR) * 1e6, r.no_cohesion_um, 5e-6) << "j " << r.j;
    EXPECT_NEAR(cohesive_pair_overlap(f, k, 1000.0, kR) * 1e6, r.cohesion_um, 5e-6) << "j " << r.j;
  }
  EXPECT_NEAR(cohesive_wall_overlap(40 * m * kG, kw, 0.0, kR) * 1e6, 4.89485, 5e-6);
  EXPECT_NEAR(cohesive_wall_overlap(40 * m * kG, kw, 1000.0, kR) * 1e6, 4.99040, 5e-6);
}

// V1 static force laws: the SJKR areas make the printed net forces at delta = 1e-5 and 1e-4 m.
TEST(TheoryOverlap, SjkrAreasReproduceV1Forces) {
  const double k = pair_hertz_stiffness(kE, kNu, kR);
  const double kw = hertz_stiffness(effective_modulus(kE, kNu), kR);
  struct Row {
    double delta, pair, wall;
  };
  for (const Row& r : {Row{1e-5, 2.7058413e-3, 3.8038368e-3}, Row{1e-4, 8.6420710e-2, 1.2200761e-1}}) {
    const double fp = k * std::pow(r.delta, 1.5) - cohesive_force(1000, sjkr_area_pair(kR, r.delta));
    const double fw = kw * std::pow(r.delta, 1.5) - cohesive_force(1000, sjkr_area_wall(kR, r.delta));
    EXPECT_NEAR(fp, r.pair, 1e-7 * r.pair);
    EXPECT_NEAR(fw, r.wall, 1e-7 * r.wall);
  }
  // The paper's A_c = -(pi/4)(delta^2 - 4 R delta) is the same area.
  const double d = 3e-5;
  EXPECT_NEAR(sjkr_area_pair(kR, d), -M_PI / 4 * (d * d - 4 * kR * d), 1e-20);
}

// With no load, a cohesive contact still sits at the overlap where spring and cohesion balance.
TEST(TheoryOverlap, UnloadedCohesiveContactHasPositiveOverlap) {
  const double k = pair_hertz_stiffness(kE, kNu, kR);
  const double d = cohesive_pair_overlap(0.0, k, 1000.0, kR);
  ASSERT_GT(d, 0.0);
  EXPECT_NEAR(k * std::pow(d, 1.5), 1000.0 * sjkr_area_pair(kR, d), 1e-12);
  EXPECT_EQ(cohesive_pair_overlap(0.0, k, 0.0, kR), 0.0);
}
