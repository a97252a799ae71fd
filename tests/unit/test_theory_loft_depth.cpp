// The loft balance (paper eq. 12) against the paper's Table "loft depth" and PHYSICS.md V11.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "theory/loft_depth.h"
#include "theory/parameters.h"
#include "theory_rounding.h"

using namespace sid::theory;
using sid::test::RoundsTo;

namespace {

// The table's base: v0 = 10 m/s, phi = 0.62, theta = 1 deg (the Parameters defaults).
Parameters base() {
  return Parameters{};
}

struct Row {
  const char* name;
  double Parameters::*member;
  double value;
  double z_cm;   // printed, 2 decimals
  double Rc_mm;  // printed, 1 decimal
};

// The rows for E, rho, k_c and mu (the g rows follow another convention, tested below).
const Row kRows[] = {
    {"E 5 MPa", &Parameters::youngs_modulus, 5e6, 2.42, 12.6},
    {"E 50 MPa", &Parameters::youngs_modulus, 50e6, 6.53, 31.7},
    {"E 500 MPa", &Parameters::youngs_modulus, 500e6, 16.83, 79.5},
    {"E 5 GPa", &Parameters::youngs_modulus, 5e9, 42.69, 199.8},
    {"E 50 GPa", &Parameters::youngs_modulus, 50e9, 107.64, 501.8},
    {"rho 0.8", &Parameters::density, 800, 3.97, 19.9},
    {"rho 3", &Parameters::density, 3000, 2.23, 11.7},
    {"rho 10", &Parameters::density, 10000, 1.28, 7.2},
    {"rho 25", &Parameters::density, 25000, 0.81, 5.0},
    {"k_c 0", &Parameters::cohesion_energy_density, 0, 2.44, 12.6},
    {"k_c 0.1 kPa", &Parameters::cohesion_energy_density, 100, 2.44, 12.6},
    {"k_c 1 kPa", &Parameters::cohesion_energy_density, 1000, 2.42, 12.6},
    {"k_c 10 kPa", &Parameters::cohesion_energy_density, 10000, 2.25, 12.6},
    {"mu 0.4", &Parameters::friction, 0.4, 0.81, 5.0},
    {"mu 1", &Parameters::friction, 1.0, 2.42, 12.6},
    {"mu 1.8", &Parameters::friction, 1.8, 4.58, 22.7},
};

const Row kGravityRows[] = {
    {"g 0.1", &Parameters::gravity, 0.1, 43.74, 204.8},
    {"g 1.625", &Parameters::gravity, 1.625, 2.69, 12.6},
    {"g 3.721", &Parameters::gravity, 3.721, 1.18, 5.5},
    {"g 9.8", &Parameters::gravity, 9.8, 0.45, 2.1},
};

Parameters with(const Row& r) {
  Parameters p = base();
  p.*r.member = r.value;
  return p;
}

}  // namespace

TEST(TheoryLoftDepth, BaseCase) {
  const Solution z = loft_depth(base()), rc = critical_radius(base());
  ASSERT_TRUE(z.value) << z.reason;
  ASSERT_TRUE(rc.value) << rc.reason;
  EXPECT_TRUE(RoundsTo(*z.value * 100, 2.42, 2));
  EXPECT_NEAR(*z.value * 100, 2.423, 5e-4);   // V11
  EXPECT_NEAR(*rc.value * 1e3, 12.51, 5e-3);  // V11 (the paper prints 12.6, see CriticalRadiusColumn...)
  // At z_LD the two sides of eq. 12 balance.
  const LoftBalance b = loft_balance(base(), *z.value);
  EXPECT_NEAR(b.residual(), 0.0, 1e-12 * b.lift);
}

TEST(TheoryLoftDepth, PrintedRowsForEnergyDensityFrictionAndCohesion) {
  for (const Row& r : kRows) {
    const Solution z = loft_depth(with(r));
    ASSERT_TRUE(z.value) << r.name << ": " << z.reason;
    EXPECT_TRUE(RoundsTo(*z.value * 100, r.z_cm, 2)) << r.name;
  }
}

// The printed g rows drop the (4/3) pi R^3 self-weight (PHYSICS.md D9): sid's default keeps it and so differs
// (its g = 1.625 row must equal the E = 5 MPa row, 2.42, not the printed 2.69); dropping the term reproduces
// all four printed values.
TEST(TheoryLoftDepth, GravityRowsDropTheSelfWeight) {
  const LoftConvention no_weight{.self_weight = false, .cohesion = true};
  for (const Row& r : kGravityRows) {
    const Solution as_printed = loft_depth(with(r), no_weight);
    ASSERT_TRUE(as_printed.value) << r.name;
    EXPECT_TRUE(RoundsTo(*as_printed.value * 100, r.z_cm, 2)) << r.name;
    const Solution eq12 = loft_depth(with(r));
    ASSERT_TRUE(eq12.value) << r.name;
    EXPECT_FALSE(RoundsTo(*eq12.value * 100, r.z_cm, 2)) << r.name;
  }
  // V11: with the term, 43.47 / 2.423 / 0.907 / 0.177 cm.
  const double expected[] = {43.47, 2.423, 0.907, 0.177};
  for (int i = 0; i < 4; ++i)
    EXPECT_NEAR(*loft_depth(with(kGravityRows[i])).value * 100, expected[i], 0.0051) << kGravityRows[i].name;
}

// sid's R_c (eq. 12 at z = 0 as written) against V11: base 12.51, E = 500 MPa 79.51, E = 50 GPa 501.8,
// rho = 25 4.99, g = 9.8 2.07, mu = 0.4 5.00 mm.
TEST(TheoryLoftDepth, CriticalRadiusMatchesV11) {
  struct Case {
    double Parameters::*member;
    double value, Rc_mm, tol;
  };
  for (const Case& c :
       {Case{&Parameters::youngs_modulus, 5e6, 12.51, 0.005},
        Case{&Parameters::youngs_modulus, 500e6, 79.51, 0.005},
        Case{&Parameters::youngs_modulus, 50e9, 501.8, 0.05}, Case{&Parameters::density, 25000, 4.99, 0.005},
        Case{&Parameters::gravity, 9.8, 2.07, 0.005}, Case{&Parameters::friction, 0.4, 5.00, 0.005}}) {
    Parameters p = base();
    p.*c.member = c.value;
    const Solution rc = critical_radius(p);
    ASSERT_TRUE(rc.value) << rc.reason;
    EXPECT_NEAR(*rc.value * 1e3, c.Rc_mm, c.tol);
  }
}

// The printed R_c column is eq. 12 at z = 0 without the cohesion term, for every row (which is why it never
// moves with k_c). sid reproduces all 20 printed values that way.
TEST(TheoryLoftDepth, CriticalRadiusColumnIsTheCohesionlessSolve) {
  const LoftConvention no_cohesion{.self_weight = true, .cohesion = false};
  std::vector<Row> rows(std::begin(kRows), std::end(kRows));
  rows.insert(rows.end(), std::begin(kGravityRows), std::end(kGravityRows));
  for (const Row& r : rows) {
    const Solution rc = critical_radius(with(r), no_cohesion);
    ASSERT_TRUE(rc.value) << r.name << ": " << rc.reason;
    EXPECT_TRUE(RoundsTo(*rc.value * 1e3, r.Rc_mm, 1)) << r.name;
  }
  // With cohesion the base R_c (12.51) does not round to the printed 12.6.
  EXPECT_FALSE(RoundsTo(*critical_radius(base()).value * 1e3, 12.6, 1));
}

// Lift and weight scale as R^2 and R^3 at z = 0, so R_c is where the residual over R^2 changes sign.
TEST(TheoryLoftDepth, NoLoftingBeyondTheCriticalRadius) {
  const double rc = *critical_radius(base()).value;
  Parameters p = base();
  p.radius = 0.999 * rc;
  EXPECT_TRUE(loft_depth(p).value);
  EXPECT_LT(*loft_depth(p).value, 1e-2 * rc);  // z_LD falls linearly to 0 at R_c
  p.radius = 1.001 * rc;
  const Solution none = loft_depth(p);
  EXPECT_FALSE(none.value);
  EXPECT_NE(none.reason.find("above R_c"), std::string::npos) << none.reason;
}

// mu = 0: the printed n/a. The wavefront has no vertical component, so there is no root at all.
TEST(TheoryLoftDepth, FrictionlessHasNoAnswer) {
  Parameters p = base();
  p.friction = 0;
  const Solution z = loft_depth(p), rc = critical_radius(p);
  EXPECT_FALSE(z.value);
  EXPECT_FALSE(rc.value);
  EXPECT_NE(z.reason.find("mu sin(theta) = 0"), std::string::npos) << z.reason;
  p = base();
  p.wavefront_angle = 0;
  EXPECT_FALSE(loft_depth(p).value);
}

TEST(TheoryLoftDepth, DegenerateInputsGiveReasonsNotCrashes) {
  Parameters p = base();
  p.gravity = 0;
  EXPECT_FALSE(loft_depth(p).value);
  EXPECT_FALSE(critical_radius(p).value);
  EXPECT_FALSE(loft_depth(p).reason.empty());
  // Without the self-weight, nothing opposes the lift at z = 0 for any R.
  EXPECT_FALSE(critical_radius(base(), {.self_weight = false, .cohesion = true}).value);
  // Cohesion stronger than the wavefront force: no radius lofts at the surface.
  p = base();
  p.cohesion_energy_density = 1e6;
  const Solution rc = critical_radius(p);
  EXPECT_FALSE(rc.value);
  EXPECT_NE(rc.reason.find("cohesion"), std::string::npos) << rc.reason;
}

// The wavefront angle enters as sin(theta): doubling mu sin(theta) doubles the lift.
TEST(TheoryLoftDepth, AngleAndFrictionEnterAsTheirProduct) {
  Parameters a = base(), b = base();
  a.friction = 0.5;
  b.wavefront_angle = std::asin(0.5 * std::sin(std::numbers::pi / 180));
  EXPECT_NEAR(*loft_depth(a).value, *loft_depth(b).value, 1e-12);
}
