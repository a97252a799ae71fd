// Wavefront forces: Pal's 1-D peak force (paper eq. 10) and the 3-D scaling (eq. 11), PHYSICS.md V7/V11.
#include <gtest/gtest.h>

#include <cmath>

#include "theory/material_relations.h"
#include "theory/overlap_depth.h"
#include "theory/wavefront_force.h"

using namespace sid::theory;

namespace {
constexpr double kR = 1.25e-3, kE = 5e6, kNu = 0.2, kRho = 2500;
double mass() {
  return particle_mass(kR, kRho);
}
double stiffness() {
  return pair_hertz_stiffness(kE, kNu, kR);
}
}  // namespace

TEST(TheoryWavefront, PalPeakForceMatchesV7) {
  const double Es = effective_modulus(kE, kNu), Rs = effective_radius(kR);
  EXPECT_NEAR(pal_peak_force(mass(), Es, Rs, 1.0), 0.0930310, 1e-7);
  EXPECT_NEAR(pal_peak_force(mass(), Es, Rs, 10.0), 1.474442, 1e-6);
}

TEST(TheoryWavefront, EnergyEstimateMatchesV7) {
  EXPECT_NEAR(energy_peak_force(stiffness(), mass(), 1.0), 0.1659664, 1e-7);
  EXPECT_NEAR(energy_peak_force(stiffness(), mass(), 10.0), 2.630390, 1e-6);
  // Pal's 0.719 is 0.5605 x the energy form, i.e. C_1,1D = 0.5595 in eq. 11 (PHYSICS.md V7, to 3 digits).
  const double Es = effective_modulus(kE, kNu), Rs = effective_radius(kR);
  EXPECT_NEAR(pal_peak_force(mass(), Es, Rs, 10.0) / energy_peak_force(stiffness(), mass(), 10.0), 0.5605,
              5e-4);
}

TEST(TheoryWavefront, ThreeDimensionalForceBaseCase) {
  // V11: F_m base (C_1 = 7.3e-3) = 19.20 mN; eq. 11 "reduces to the form of eq. 10" (same power laws).
  const double F = wavefront_force_3d(kScalingCoefficient, stiffness(), mass(), 10.0);
  EXPECT_NEAR(F * 1e3, 19.20, 0.005);
  EXPECT_DOUBLE_EQ(kScalingCoefficient, 7.3e-3);
  EXPECT_DOUBLE_EQ(kScalingCoefficientSigma, 3.2e-3);
  // F ~ rho^{3/5} E^{2/5} v0^{6/5} R^2 (the paper's section 2.3).
  const auto f = [](double E, double rho, double R, double v) {
    return wavefront_force_3d(kScalingCoefficient, pair_hertz_stiffness(E, kNu, R), particle_mass(R, rho), v);
  };
  EXPECT_NEAR(f(kE, kRho * 32, kR, 10) / F, 8.0, 1e-12);
  EXPECT_NEAR(f(kE * 32, kRho, kR, 10) / F, 4.0, 1e-12);
  EXPECT_NEAR(f(kE, kRho, kR, 10 * 32) / F, 64.0, 1e-10);
  EXPECT_NEAR(f(kE, kRho, 2 * kR, 10) / F, 4.0, 1e-12);
  // delta_m = (F_m / k)^{2/3} is the Hertz overlap that carries F_m.
  const double dm = hertz_overlap(F, stiffness());
  EXPECT_NEAR(stiffness() * std::pow(dm, 1.5), F, 1e-15);
}
