// sid prepare's time steps and rest damping (issue 13): once landed the bed steps at the Hertz contact time
// of a tenth of the arrival speed (t_c ~ v^-1/5, so 10^(1/5) longer), and its background damping time is the
// bed height over the paper's sound speed at the floor (eq. 5), computed here from the printed formulas.
#include <gtest/gtest.h>

#include <cmath>

#include "channel/prepare_plan.h"
#include "support/base_case.h"

using namespace sid;

namespace {

constexpr double kR = 1.25e-3, kG = 1.625;

struct Bed {
  std::vector<Species> species{test::base_species()};
  Domain d;
  MaterialTable mt{species, test::bare_interaction(0.55)};
  Bed() {
    d.lo = Vec3(0, 0, 0);
    d.hi = Vec3(0.25, 0.02, 0.2);
  }
  PreparePlan plan(const PrepareSpec& P, double dt_given = 0, double g = kG) const {
    return plan_preparation(P, species, d, g, mt, mt, 0, kR, kR, dt_given);
  }
};

// Paper eqs. 3-5 as printed: F0 = rho phi z pi R^2 g, delta0 = 2 (3 (1-nu^2) F0 / (4E))^(2/3) / R^(1/3),
// c0 = (sqrt 3 / 2) sqrt(E (2R)^(1/2) / (3 (1-nu^2) m) delta0^(1/2) 6 R^2).
double paper_c0(double E, double nu, double rho, double R, double phi, double g, double z) {
  const double m = 4.0 / 3.0 * M_PI * R * R * R * rho;
  const double f0 = rho * phi * z * M_PI * R * R * g;
  const double d0 = 2.0 * std::pow(3.0 * (1 - nu * nu) * f0 / (4.0 * E), 2.0 / 3.0) / std::cbrt(R);
  return std::sqrt(3.0) / 2.0 *
         std::sqrt(E * std::sqrt(2 * R) / (3 * (1 - nu * nu) * m) * std::sqrt(d0) * 6 * R * R);
}

}  // namespace

TEST(PreparePlan, LandedBedStepsAtTheContactTimeOfATenthOfTheArrivalSpeed) {
  const Bed b;
  PrepareSpec P;
  const PreparePlan p = b.plan(P);
  EXPECT_NEAR(p.dt_rest / p.dt, std::pow(10.0, 0.2), 1e-12);
  EXPECT_EQ(p.zero_every, static_cast<std::uint64_t>(0.01 / p.dt_rest));  // settle intervals stay 0.01 s
  // A given time step is kept throughout; a resettle starts at rest, so it has one step too.
  const PreparePlan given = b.plan(P, 2e-6);
  EXPECT_EQ(given.dt, 2e-6);
  EXPECT_EQ(given.dt_rest, 2e-6);
  P.from = "bed.h5";
  const PreparePlan resettle = b.plan(P);
  EXPECT_EQ(resettle.dt_rest, resettle.dt);
}

TEST(PreparePlan, RestDampingTimeIsTheBedHeightOverTheFloorSoundSpeed) {
  const Bed b;
  PrepareSpec P;
  P.preset = "medium";
  const double m = test::base_mass();
  const double c0 = paper_c0(5e6, 0.2, 2500, kR, 0.59, kG, 0.2);
  EXPECT_NEAR(m / b.plan(P).gamma, 0.2 / c0, 1e-12);
  // A stiffer grain rings faster and is damped faster: tau ~ E^-1/3 at a fixed bed.
  Bed stiff;
  stiff.species[0].youngs_modulus = 5e7;
  EXPECT_NEAR(m / stiff.plan(P).gamma, 0.2 / paper_c0(5e7, 0.2, 2500, kR, 0.59, kG, 0.2), 1e-12);
  // The configured time wins; 0 switches the damping off; without gravity there is no weight to carry.
  P.settle_damping_time = 0.03;
  EXPECT_NEAR(m / b.plan(P).gamma, 0.03, 1e-15);
  P.settle_damping_time = 0;
  EXPECT_EQ(b.plan(P).gamma, 0.0);
  P.settle_damping_time = -1;
  EXPECT_NEAR(m / b.plan(P, 0, 0.0).gamma, 0.01, 1e-15);
}

TEST(PreparePlan, ResettleRelaxEndsAtTheSettlesBalance) {
  // The relax ends at rest (the settle's balance), not at the fill's looser one: a swapped bed still sinking
  // into its new overlaps would be locked by the final friction (docs/preparation.md).
  const Bed b;
  PrepareSpec P;
  P.from = "bed.h5";
  EXPECT_EQ(b.plan(P).relax_unbalanced_tol, 0.02);
  EXPECT_EQ(b.plan(P).fill_unbalanced_tol, 0.1);
  P.settle_unbalanced = 0.01;
  EXPECT_EQ(b.plan(P).relax_unbalanced_tol, 0.01);
  P.relax_unbalanced = 0.05;
  EXPECT_EQ(b.plan(P).relax_unbalanced_tol, 0.05);
}
