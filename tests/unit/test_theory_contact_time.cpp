// Binary Hertz impact and the paper's tau_c columns (eq. 8), PHYSICS.md V2 and D4.
#include <gtest/gtest.h>

#include "theory/contact_time.h"
#include "theory/material_relations.h"
#include "theory_rounding.h"

using namespace sid::theory;
using sid::test::RoundsTo;
using sid::test::RoundsToSignificant;

namespace {

struct Pair {
  double m_eff, E_eff, R_eff;
};
Pair pair_of(double E, double rho, double R) {
  return {particle_mass(R, rho) / 2, effective_modulus(E, 0.2), effective_radius(R)};
}
double paper_tau(double E, double rho, double R, double v) {
  const Pair p = pair_of(E, rho, R);
  return paper_contact_time(p.m_eff, p.E_eff, p.R_eff, v);
}

}  // namespace

TEST(TheoryContactTime, HertzConstantIsTheExactIntegral) {
  EXPECT_NEAR(hertz_contact_time_constant(), 2.9432752, 1e-7);
  // Independent check: 2 int_0^1 dx / sqrt(1 - x^{5/2}) with x = 1 - u^2 (removes the endpoint singularity).
  double sum = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double u = (i + 0.5) / n, x = 1 - u * u;
    sum += 2 * u / std::sqrt(1 - std::pow(x, 2.5)) / n;
  }
  EXPECT_NEAR(2 * sum, hertz_contact_time_constant(), 1e-6);
}

TEST(TheoryContactTime, BinaryImpactMatchesPhysicsV2) {
  const Pair p = pair_of(5e6, 2500, 1.25e-3);
  EXPECT_NEAR(hertz_max_overlap(p.m_eff, p.E_eff, p.R_eff, 10.0), 7.366081e-4, 1e-10);
  EXPECT_NEAR(hertz_max_force(p.m_eff, p.E_eff, p.R_eff, 10.0), 1.735410, 1e-6);
  EXPECT_NEAR(hertz_contact_time(p.m_eff, p.E_eff, p.R_eff, 10.0), 2.168040e-4, 1e-10);
  EXPECT_NEAR(paper_contact_time(p.m_eff, p.E_eff, p.R_eff, 10.0), 2.165628e-4, 1e-10);
  EXPECT_NEAR(hertz_max_overlap(p.m_eff, p.E_eff, p.R_eff, 1.0), 1.167445e-4, 1e-10);
  EXPECT_NEAR(hertz_max_force(p.m_eff, p.E_eff, p.R_eff, 1.0), 0.1094970, 1e-7);
  EXPECT_NEAR(hertz_contact_time(p.m_eff, p.E_eff, p.R_eff, 1.0), 3.436112e-4, 1e-10);
  // Sphere on a same-material wall (V3): m* = m, R* = R.
  const double m = particle_mass(1.25e-3, 2500), Es = effective_modulus(5e6, 0.2);
  EXPECT_NEAR(hertz_max_overlap(m, Es, 1.25e-3, 1.0), 1.341042e-4, 1e-10);
  EXPECT_NEAR(hertz_max_force(m, Es, 1.25e-3, 1.0), 0.1906453, 1e-7);
  EXPECT_NEAR(hertz_contact_time(m, Es, 1.25e-3, 1.0), 3.947056e-4, 1e-10);
}

// Every tau_c the paper prints that is not a typo, to its 4 significant digits (3 for 2.17e-3).
TEST(TheoryContactTime, PaperEquationReproducesPrintedTauC) {
  struct Row {
    double E, rho, R, v, printed;
    int digits;
  };
  const double R = 1.25e-3;
  for (const Row& r : {Row{5e6, 2500, R, 10, 2.166e-4, 4}, Row{50e6, 2500, R, 10, 8.622e-5, 4},
                       Row{200e6, 2500, R, 63.24, 3.424e-5, 4}, Row{200e6, 2500, R, 10, 4.952e-5, 4},
                       Row{500e6, 2500, R, 100, 2.166e-5, 4}, Row{500e6, 2500, R, 10, 3.432e-5, 4},
                       Row{5e9, 2500, R, 316.23, 6.848e-6, 4}, Row{5e9, 2500, R, 10, 1.366e-5, 4},
                       Row{5e6, 800, R, 10, 1.373e-4, 4}, Row{5e6, 1500, R, 10, 1.765e-4, 4},
                       Row{5e6, 5000, R, 10, 2.858e-4, 4}, Row{5e6, 10000, R, 10, 3.771e-4, 4},
                       Row{5e6, 15000, R, 10, 4.434e-4, 4}, Row{5e6, 25000, R, 10, 5.440e-4, 4},
                       Row{5e6, 2500, 0.125e-3, 10, 2.166e-5, 4}, Row{5e6, 2500, 0.5e-3, 10, 8.663e-5, 4},
                       Row{5e6, 2500, 5e-3, 10, 8.663e-4, 4}, Row{5e6, 2500, 12.5e-3, 10, 2.17e-3, 3}})
    EXPECT_TRUE(RoundsToSignificant(paper_tau(r.E, r.rho, r.R, r.v), r.printed, r.digits))
        << "E " << r.E << " rho " << r.rho << " R " << r.R << " v0 " << r.v;
}

// The three typo entries (PHYSICS.md V2): the printed tau_c is far off, sid gives the corrected value, and
// the paper's own dt/tau_c column (dt = 1e-6) agrees with the corrected value to within its last digit.
TEST(TheoryContactTime, ThreeTypoEntriesAreCorrectedByTheirOwnDtColumn) {
  struct Row {
    double E, v, printed_tau, corrected_tau, printed_percent;
  };
  const double R = 1.25e-3;
  for (const Row& r : {Row{20e6, 20, 1.733e-4, 1.083e-4, 0.92}, Row{20e6, 10, 1.990e-4, 1.244e-4, 0.81},
                       Row{50e6, 31.623, 6.848e-4, 6.848e-5, 1.46}}) {
    const double tau = paper_tau(r.E, 2500, R, r.v);
    EXPECT_TRUE(RoundsToSignificant(tau, r.corrected_tau, 4)) << "E " << r.E << " v0 " << r.v;
    EXPECT_GT(std::abs(tau / r.printed_tau - 1), 0.3) << "the printed entry should be the typo";
    EXPECT_NEAR(100 * 1e-6 / tau, r.printed_percent, 0.01) << "E " << r.E << " v0 " << r.v;
  }
}

// The dt/tau_c columns: within one unit of the last printed digit. Rounding is exact except the E = 20 MPa,
// v0 = 10 row (0.804 printed 0.81) and E = 50 MPa, v0 = 10 (1.160 printed 1.15). The R = 0.5 mm row prints
// 1.15 % with dt = 1e-7, which only fits dt = 1e-6.
TEST(TheoryContactTime, PaperDtOverTauColumns) {
  struct Row {
    double E, rho, R, v, dt, printed_percent;
  };
  const double R = 1.25e-3;
  for (const Row& r : {Row{5e6, 2500, R, 10, 1e-6, 0.46}, Row{50e6, 2500, R, 10, 1e-6, 1.15},
                       Row{200e6, 2500, R, 63.24, 1e-7, 0.29}, Row{200e6, 2500, R, 10, 1e-7, 0.20},
                       Row{500e6, 2500, R, 100, 1e-7, 0.46}, Row{500e6, 2500, R, 10, 1e-7, 0.29},
                       Row{5e9, 2500, R, 316.23, 1e-7, 1.46}, Row{5e9, 2500, R, 10, 1e-7, 0.73},
                       Row{5e6, 800, R, 10, 1e-6, 0.73}, Row{5e6, 1500, R, 10, 1e-6, 0.57},
                       Row{5e6, 5000, R, 10, 1e-6, 0.35}, Row{5e6, 10000, R, 10, 1e-6, 0.27},
                       Row{5e6, 15000, R, 10, 1e-6, 0.23}, Row{5e6, 25000, R, 10, 1e-6, 0.18},
                       Row{5e6, 2500, 0.125e-3, 10, 1e-7, 0.46}, Row{5e6, 2500, 5e-3, 10, 1e-6, 0.12},
                       Row{5e6, 2500, 12.5e-3, 10, 1e-6, 0.046}})
    EXPECT_NEAR(100 * r.dt / paper_tau(r.E, r.rho, r.R, r.v), r.printed_percent,
                r.printed_percent < 0.1 ? 1e-3 : 0.01)
        << "E " << r.E << " rho " << r.rho << " R " << r.R;
  const double tau_05 = paper_tau(5e6, 2500, 0.5e-3, 10);
  EXPECT_TRUE(RoundsTo(100 * 1e-6 / tau_05, 1.15, 2));
  EXPECT_FALSE(RoundsTo(100 * 1e-7 / tau_05, 1.15, 2));
}

// tau ~ rho^{2/5} R E^{-2/5} v0^{-1/5} (PHYSICS.md V2); the paper's prefactor is C_H rounded down by 0.11 %.
TEST(TheoryContactTime, ScalingAndPrefactor) {
  const double base = paper_tau(5e6, 2500, 1.25e-3, 10);
  EXPECT_NEAR(paper_tau(5e6, 2500 * 32, 1.25e-3, 10) / base, 4.0, 1e-12);
  EXPECT_NEAR(paper_tau(5e6, 2500, 2.5e-3, 10) / base, 2.0, 1e-12);
  EXPECT_NEAR(paper_tau(5e6 * 32, 2500, 1.25e-3, 10) / base, 0.25, 1e-12);
  EXPECT_NEAR(paper_tau(5e6, 2500, 1.25e-3, 320) / base, 0.5, 1e-12);
  const Pair p = pair_of(5e6, 2500, 1.25e-3);
  EXPECT_NEAR(hertz_contact_time(p.m_eff, p.E_eff, p.R_eff, 10) / base - 1, 2.9432752 / 2.94 - 1, 1e-7);
}
