// Bulk sound speed c0 (paper eq. 5) and its depth average against PHYSICS.md V11 and the paper's c0 column
// (Table "validity"). The paper's averages sit a constant 5.75 % above the continuous average
// (docs/theory.md): the tests check c0 at depth, the ratios between cases, and that one factor explains every
// printed value.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "theory/sound_speed.h"

using namespace sid::theory;

namespace {
constexpr double kR = 1.25e-3, kE = 5e6, kNu = 0.2, kRho = 2500, kG = 1.625, kPhi = 0.62;

struct Case {
  const char* name;
  double E, rho, R, g, phi, printed;
};
// phi = 0.58 for the medium-filled beds (R sweep and lunar-like), 0.62 for the compact ones.
const std::vector<Case>& paper_cases() {
  static const std::vector<Case> cases = {
      {"base", 5e6, 2500, kR, kG, kPhi, 8.65},
      {"E 50 MPa", 50e6, 2500, kR, kG, kPhi, 18.64},
      {"E 500 MPa", 500e6, 2500, kR, kG, kPhi, 40.17},
      {"E 5 GPa", 5e9, 2500, kR, kG, kPhi, 86.54},
      {"E 50 GPa", 50e9, 2500, kR, kG, kPhi, 186.44},
      {"rho 0.8", 5e6, 800, kR, kG, kPhi, 12.65},
      {"rho 10", 5e6, 10000, kR, kG, kPhi, 5.45},
      {"rho 25", 5e6, 25000, kR, kG, kPhi, 4.02},
      {"g 0.1", 5e6, 2500, kR, 0.1, kPhi, 5.44},
      {"g 3.721", 5e6, 2500, kR, 3.721, kPhi, 9.93},
      {"g 9.8", 5e6, 2500, kR, 9.8, kPhi, 11.68},
      {"R 125 um", 5e6, 2500, 0.125e-3, kG, 0.58, 5.83},
      {"R 0.5 mm", 5e6, 2500, 0.5e-3, kG, 0.58, 7.35},
      {"R 5 mm", 5e6, 2500, 5e-3, kG, 0.58, 10.78},
      {"R 12.5 mm", 5e6, 2500, 12.5e-3, kG, 0.58, 12.56},
      {"lunar-like", 500e6, 3000, 0.125e-3, kG, 0.58, 25.47},
  };
  return cases;
}

double mean_c0(const Case& c) {
  return sound_speed_depth_average(c.E, kNu, c.rho, c.R, c.phi, c.g, kPaperChannelDepthRadii * c.R);
}

}  // namespace

TEST(TheorySoundSpeed, ContinuousAveragesMatchPhysicsV11) {
  const auto avg = [](double E, double rho, double g) {
    return sound_speed_depth_average(E, kNu, rho, kR, kPhi, g, 160 * kR);
  };
  EXPECT_NEAR(avg(kE, kRho, kG), 8.183, 5e-4);
  EXPECT_NEAR(avg(50e6, kRho, kG), 17.63, 5e-3);
  EXPECT_NEAR(avg(kE, 800, kG), 11.96, 5e-3);
  EXPECT_NEAR(avg(kE, kRho, 0.1), 5.142, 5e-4);
}

// (6/7) c0(H) is the exact mean of eq. 5 over 0..H; check it by quadrature in s = (z/H)^{1/6}.
TEST(TheorySoundSpeed, AverageIsTheDepthMeanOfEq5) {
  const double H = 160 * kR;
  double sum = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const double s = (i + 0.5) / n, z = H * std::pow(s, 6);  // dz = 6 H s^5 ds
    sum += sound_speed_at_depth(kE, kNu, kRho, kR, kPhi, kG, z) * 6 * std::pow(s, 5) / n;
  }
  EXPECT_NEAR(sound_speed_depth_average(kE, kNu, kRho, kR, kPhi, kG, H), sum, 1e-6 * sum);
}

// The paper's statements after eq. 5: c0 ~ E^{1/3} rho^{-1/3}, independent of R at a given depth z, so
// ~R^{1/6} in a channel 160 R deep.
TEST(TheorySoundSpeed, ScalingsStatedByThePaper) {
  const double z = 0.1, c = sound_speed_at_depth(kE, kNu, kRho, kR, kPhi, kG, z);
  EXPECT_NEAR(sound_speed_at_depth(8 * kE, kNu, kRho, kR, kPhi, kG, z) / c, 2.0, 1e-12);
  EXPECT_NEAR(sound_speed_at_depth(kE, kNu, 8 * kRho, kR, kPhi, kG, z) / c, 0.5, 1e-12);
  EXPECT_NEAR(sound_speed_at_depth(kE, kNu, kRho, 10 * kR, kPhi, kG, z) / c, 1.0, 1e-12);
  EXPECT_NEAR(sound_speed_at_depth(kE, kNu, kRho, kR, kPhi, kG, 64 * z) / c, 2.0, 1e-12);
  const double a = sound_speed_depth_average(kE, kNu, kRho, kR, kPhi, kG, 160 * kR);
  const double b = sound_speed_depth_average(kE, kNu, kRho, 64 * kR, kPhi, kG, 160 * 64 * kR);
  EXPECT_NEAR(b / a, 2.0, 1e-12);
}

// Ratios to the base case agree with the paper's to the printed rounding, case by case.
TEST(TheorySoundSpeed, RatiosBetweenPaperCasesMatch) {
  const Case& base = paper_cases().front();
  for (const Case& c : paper_cases()) {
    const double printed = c.printed / base.printed, sid = mean_c0(c) / mean_c0(base);
    const double tol = printed * (0.005 / c.printed + 0.005 / base.printed);
    EXPECT_NEAR(sid, printed, tol) << c.name;
  }
}

// Every printed c0 equals one constant factor times sid's continuous average: the intersection of the
// per-row intervals [(printed - 0.005) / sid, (printed + 0.005) / sid] is not empty, and holds 1.05753.
// (PHYSICS.md V11 quotes "5.7 %"; a depth-sampling convention would have to produce this factor.)
TEST(TheorySoundSpeed, PaperAveragesAreOneConstantFactorAboveTheContinuousMean) {
  double lo = 0, hi = 10;
  for (const Case& c : paper_cases()) {
    const double m = mean_c0(c);
    lo = std::max(lo, (c.printed - 0.005) / m);
    hi = std::min(hi, (c.printed + 0.005) / m);
  }
  EXPECT_LT(lo, hi);
  EXPECT_LE(lo, 1.05753);
  EXPECT_GE(hi, 1.05753);
  // 1.25^{1/4} (as if delta0 were 25 % larger) is close but excluded by the 5-digit E = 50 GPa entry.
  EXPECT_LT(std::pow(1.25, 0.25), lo);
}
