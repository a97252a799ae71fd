// `sid fit`'s mathematics (src/campaign/fit_*.h, student_t.h): Student t quantiles against closed forms and
// printed tables, C_1 and r^2 against hand-computed fractions, and synthetic sweeps made with eq. 11 and a
// known C_1 and exponent (seeded noise): recovered within their intervals, and the 95 % intervals cover the
// truth 95 % of the time. Degenerate sweeps give errors or notes, never nan. And which runs form a sweep.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "campaign/fit_scaling.h"
#include "campaign/fit_sweeps.h"
#include "campaign/student_t.h"
#include "campaign/sweep.h"
#include "theory/material_relations.h"
#include "theory/wavefront_force.h"

using namespace sid;

namespace {

// Standard normal deviates by Box-Muller from mt19937's raw words (its output is fixed by the standard;
// std::normal_distribution's is not).
struct Normal {
  std::mt19937 gen;
  explicit Normal(unsigned seed) : gen(seed) {}
  double operator()() {
    const double u1 = (gen() + 1.0) / 4294967297.0, u2 = (gen() + 1.0) / 4294967297.0;
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
  }
};

// Eq. 11 with C_1 = 1 for the paper's base material with one parameter changed.
double model(double E, double rho, double R, double v0) {
  const double k = theory::pair_hertz_stiffness(E, 0.2, R);
  return theory::wavefront_force_3d(1.0, k, theory::particle_mass(R, rho), v0);
}

const std::vector<double> kV0 = {1.0, 3.16, 5.62, 7.5, 10.0};  // the authors' velocitysweep deck

}  // namespace

TEST(FitStudentT, IncompleteBetaClosedForms) {
  for (double x : {0.1, 0.37, 0.5, 0.9}) {
    EXPECT_NEAR(regularized_incomplete_beta(1, 1, x), x, 1e-14);
    EXPECT_NEAR(regularized_incomplete_beta(3.5, 1, x), std::pow(x, 3.5), 1e-13);
    EXPECT_NEAR(regularized_incomplete_beta(1, 2.5, x), 1 - std::pow(1 - x, 2.5), 1e-13);
  }
  EXPECT_THROW(regularized_incomplete_beta(0, 1, 0.5), std::invalid_argument);
}

TEST(FitStudentT, TwoSidedQuantilesMatchClosedFormsAndTables) {
  // dof 1 (Cauchy): tan(pi (p - 1/2)) with p = (1 + L) / 2; dof 2: L sqrt(2 / (1 - L^2)).
  EXPECT_NEAR(student_t_two_sided(0.95, 1), std::tan(std::numbers::pi * 0.475), 1e-9);
  EXPECT_NEAR(student_t_two_sided(0.95, 2), 0.95 * std::sqrt(2 / (1 - 0.95 * 0.95)), 1e-10);
  EXPECT_NEAR(student_t_two_sided(0.90, 2), 0.90 * std::sqrt(2 / (1 - 0.90 * 0.90)), 1e-10);
  // Printed t tables (two-sided 95 %).
  EXPECT_NEAR(student_t_two_sided(0.95, 3), 3.182446, 1e-6);
  EXPECT_NEAR(student_t_two_sided(0.95, 5), 2.570582, 1e-6);
  EXPECT_NEAR(student_t_two_sided(0.95, 10), 2.228139, 1e-6);
  EXPECT_NEAR(student_t_two_sided(0.95, 30), 2.042272, 1e-6);
  EXPECT_NEAR(student_t_two_sided(0.95, 1e7), 1.959964, 1e-5);  // the normal limit
  EXPECT_NEAR(student_t_cdf(-1.3, 4) + student_t_cdf(1.3, 4), 1.0, 1e-14);
  EXPECT_THROW(student_t_two_sided(0.95, 0), std::invalid_argument);
  EXPECT_THROW(student_t_two_sided(1.0, 3), std::invalid_argument);
}

TEST(FitScaling, C1AndBothR2DefinitionsByHand) {
  // F_sim = 1, 2, 4 against F_model = 1, 2, 3: C_1 = 17/14; Pearson r^2 = 81/84; R^2 = 1 - (5/14)/(14/3).
  const std::vector<double> fs = {1, 2, 4}, fm = {1, 2, 3};
  const ScalingFit s = fit_sweep(fs, fm, {});
  EXPECT_NEAR(s.c1, 17.0 / 14.0, 1e-15);
  ASSERT_TRUE(s.r2_correlation && s.r2_determination);
  EXPECT_NEAR(*s.r2_correlation, 81.0 / 84.0, 1e-14);
  EXPECT_NEAR(*s.r2_determination, 181.0 / 196.0, 1e-14);
  // C_1's interval: residual variance (5/14) / 2 over sum F_model^2 = 14, t(0.975, 2).
  const double half = student_t_two_sided(0.95, 2) * std::sqrt(5.0 / 14.0 / 2.0 / 14.0);
  EXPECT_NEAR(*s.c1_ci_high - s.c1, half, 1e-14);
  EXPECT_NEAR(s.c1 - *s.c1_ci_low, half, 1e-14);
  EXPECT_FALSE(s.measured.has_value());
  EXPECT_EQ(s.exponent_note, "the swept values are not numbers");
}

TEST(FitScaling, ExactSyntheticSweepsRecoverC1AndThePaperExponents) {
  const double c1 = 5.3e-3;
  struct Case {
    std::vector<double> x;
    double (*f)(double);
    double exponent;
  };
  const std::vector<Case> cases = {
      {kV0, [](double v) { return model(5e6, 2500, 1.25e-3, v); }, 6.0 / 5.0},
      {{5e6, 2e7, 5e7, 5e8}, [](double E) { return model(E, 2500, 1.25e-3, 10); }, 2.0 / 5.0},
      {{800, 2500, 5000, 25000}, [](double rho) { return model(5e6, rho, 1.25e-3, 10); }, 3.0 / 5.0},
      {{1.25e-4, 1e-3, 1.25e-3, 1e-2}, [](double R) { return model(5e6, 2500, R, 10); }, 2.0}};
  for (const Case& c : cases) {
    std::vector<double> fs, fm;
    for (double x : c.x) fm.push_back(c.f(x)), fs.push_back(c1 * c.f(x));
    const ScalingFit s = fit_sweep(fs, fm, c.x);
    EXPECT_NEAR(s.c1, c1, 1e-15);
    EXPECT_NEAR(*s.r2_correlation, 1.0, 1e-12);
    EXPECT_NEAR(*s.r2_determination, 1.0, 1e-12);
    ASSERT_TRUE(s.measured && s.expected);
    EXPECT_NEAR(s.measured->exponent, c.exponent, 1e-12);
    EXPECT_NEAR(s.expected->exponent, c.exponent, 1e-12);  // eq. 11's own scaling
    EXPECT_NEAR(*s.measured->ci_high - *s.measured->ci_low, 0.0, 1e-9);
  }
}

TEST(FitScaling, NoisySweepRecoversC1AndAnOtherExponentWithinTheirIntervals) {
  // F_sim = C_1 F_m,3D(v0) (v0 / 5)^0.3 x lognormal(5 %): exponent 1.5 where eq. 11 expects 1.2.
  Normal noise(12);
  std::vector<double> v0, fs, fm;
  for (int k = 0; k < 8; ++k) {
    const double v = 1.0 * std::pow(2.0, k * 0.5);
    v0.push_back(v), fm.push_back(model(5e6, 2500, 1.25e-3, v));
    fs.push_back(7.3e-3 * fm.back() * std::pow(v / 5.0, 0.3) * std::exp(0.05 * noise()));
  }
  const ScalingFit s = fit_sweep(fs, fm, v0);
  ASSERT_TRUE(s.measured && s.measured->ci_low && s.expected);
  EXPECT_LT(*s.measured->ci_low, 1.5);
  EXPECT_GT(*s.measured->ci_high, 1.5);
  EXPECT_LT(*s.measured->ci_high - *s.measured->ci_low, 0.2);  // 8 runs at 5 % pin it down
  EXPECT_NEAR(s.expected->exponent, 1.2, 1e-12);
  EXPECT_GT(*s.r2_correlation, 0.95);
}

TEST(FitScaling, NinetyFivePercentIntervalsCoverTheTruth) {
  // 2000 synthetic sweeps: the exponent's interval (lognormal noise, 5 runs) and C_1's (additive noise of
  // 10 % of the mean force) hold the true value 95 % of the time (binomial sd 0.5 %).
  Normal noise(2026);
  int exp_hits = 0, c1_hits = 0;
  const int trials = 2000;
  std::vector<double> fm;
  for (double v : kV0) fm.push_back(model(5e6, 2500, 1.25e-3, v));
  double mean_f = 0;
  for (double f : fm) mean_f += 5.3e-3 * f / fm.size();
  for (int t = 0; t < trials; ++t) {
    std::vector<double> fl, fa;
    for (double f : fm) {
      fl.push_back(5.3e-3 * f * std::exp(0.1 * noise()));
      fa.push_back(std::max(1e-12, 5.3e-3 * f + 0.1 * mean_f * noise()));
    }
    const ScalingFit a = fit_sweep(fl, fm, kV0);
    exp_hits += *a.measured->ci_low <= 1.2 && 1.2 <= *a.measured->ci_high;
    const ScalingFit b = fit_sweep(fa, fm, {});
    c1_hits += *b.c1_ci_low <= 5.3e-3 && 5.3e-3 <= *b.c1_ci_high;
  }
  EXPECT_NEAR(exp_hits / double(trials), 0.95, 0.02);
  EXPECT_NEAR(c1_hits / double(trials), 0.95, 0.02);
}

TEST(FitScaling, DegenerateSweepsAreErrorsOrNotesNotNan) {
  const std::vector<double> one = {1e-3}, fm1 = {0.1};
  try {
    fit_sweep(one, fm1, {});
    FAIL() << "one run fitted";
  } catch (const FitError& e) {
    EXPECT_NE(std::string(e.what()).find("one run"), std::string::npos) << e.what();
  }
  EXPECT_THROW(fit_sweep(std::vector<double>{}, std::vector<double>{}, {}), FitError);
  EXPECT_THROW(fit_sweep(std::vector<double>{0.0, 1e-3}, std::vector<double>{0.1, 0.2}, {}), FitError);
  EXPECT_THROW(fit_sweep(std::vector<double>{NAN, 1e-3}, std::vector<double>{0.1, 0.2}, {}), FitError);
  EXPECT_THROW(fit_sweep(std::vector<double>{1e-3, 2e-3}, std::vector<double>{0.0, 0.2}, {}), FitError);
  // Equal swept values: C_1 is fitted, the exponent is not (a note says why).
  const ScalingFit eq = fit_sweep(std::vector<double>{1e-3, 2e-3, 3e-3}, std::vector<double>{0.1, 0.2, 0.3},
                                  std::vector<double>{5, 5, 5});
  EXPECT_TRUE(std::isfinite(eq.c1));
  EXPECT_FALSE(eq.measured.has_value());
  EXPECT_NE(eq.exponent_note.find("all equal"), std::string::npos);
  // A model force that does not change (a friction sweep): no correlation, a note, no nan.
  const ScalingFit flat = fit_sweep(std::vector<double>{1e-3, 2e-3}, std::vector<double>{0.1, 0.1},
                                    std::vector<double>{0.5, 1.5});
  EXPECT_FALSE(flat.r2_correlation.has_value());
  EXPECT_FALSE(flat.r2_note.empty());
  EXPECT_NEAR(*flat.r2_determination, 0.0, 1e-15);
  // Two runs: an exponent but no interval.
  ASSERT_TRUE(flat.measured.has_value());
  EXPECT_FALSE(flat.measured->ci_low.has_value());
  EXPECT_NEAR(flat.measured->exponent, std::log(2.0) / std::log(3.0), 1e-14);
  EXPECT_FALSE(flat.measured->note.empty());
  EXPECT_THROW(fit_power_law(std::vector<double>{-1, 2}, std::vector<double>{1, 2}), FitError);
}

namespace {
SweepRun run(const std::string& id, int block, RunPoint p) {
  return {id, block, std::move(p)};
}
std::vector<std::string> ids(const std::vector<SweepRun>& runs, const SweepGroup& g) {
  std::vector<std::string> out;
  for (int i : g.runs) out.push_back(runs[i].id);
  return out;
}
}  // namespace

TEST(FitSweeps, AProductOfTwoKeysGivesTheSweepsOfEachAtTheOthersValues) {
  SweepBlock b;
  b.product = {{"impact.v0", {"1", "2"}}, {"interaction.friction", {"0.1", "0.2", "0.3"}}};
  const std::vector<RunPoint> points = expand_sweeps({b});
  std::vector<SweepRun> runs;
  for (std::size_t k = 0; k < points.size(); ++k) runs.push_back(run("r" + std::to_string(k), 0, points[k]));
  const std::vector<SweepGroup> g = group_sweeps(runs);
  ASSERT_EQ(g.size(), 5u);  // v0 at each of 3 frictions, friction at each of 2 v0
  EXPECT_EQ(g[0].key, "impact.v0");
  EXPECT_EQ(ids(runs, g[0]), (std::vector<std::string>{"r0", "r3"}));
  EXPECT_EQ(sweep_label(g[0]), "impact.v0 at interaction.friction=0.1");
  EXPECT_EQ(g[3].key, "interaction.friction");
  EXPECT_EQ(ids(runs, g[3]), (std::vector<std::string>{"r0", "r1", "r2"}));
  EXPECT_EQ(sweep_label(g[4]), "interaction.friction at impact.v0=2");
}

TEST(FitSweeps, ZippedKeysAreOneSweepAndBlocksStaySeparate) {
  SweepBlock z, single;
  z.zip = {{"species.0.youngs_modulus", {"5e6", "2e7", "5e7"}}, {"impact.v0", {"10", "20", "31.6"}}};
  single.zip = {{"interaction.friction", {"0.5"}}, {"impact.v0", {"6"}}};
  const std::vector<RunPoint> points = expand_sweeps({z, single});
  const std::vector<int> block = sweep_block_of_runs({z, single});
  ASSERT_EQ(block, (std::vector<int>{0, 0, 0, 1}));
  EXPECT_EQ(sweep_block_of_runs({}), (std::vector<int>{-1}));
  std::vector<SweepRun> runs;
  for (std::size_t k = 0; k < points.size(); ++k)
    runs.push_back(run("r" + std::to_string(k), block[k], points[k]));
  const std::vector<SweepGroup> g = group_sweeps(runs);
  ASSERT_EQ(g.size(), 1u);  // the one-run block is no sweep
  EXPECT_EQ(g[0].key, "species.0.youngs_modulus");
  EXPECT_EQ(g[0].covaried, (std::vector<std::string>{"impact.v0"}));
  EXPECT_EQ(g[0].runs.size(), 3u);
}

TEST(FitSweeps, WithoutBlocksTheRunsSharingAllButOneValueAreASweep) {
  // The example campaign's runs with no block record: v0 = 5, 10, 20, then friction 0.5, 1.5 (v0 the base's).
  const std::vector<SweepRun> runs = {run("a", -1, {{"impact.v0", "5"}}), run("b", -1, {{"impact.v0", "10"}}),
                                      run("c", -1, {{"impact.v0", "20"}}),
                                      run("d", -1, {{"interaction.friction", "0.5"}}),
                                      run("e", -1, {{"interaction.friction", "1.5"}})};
  const std::vector<SweepGroup> g = group_sweeps(runs);
  ASSERT_EQ(g.size(), 2u);
  EXPECT_EQ(g[0].key, "impact.v0");
  EXPECT_EQ(ids(runs, g[0]), (std::vector<std::string>{"a", "b", "c"}));
  EXPECT_TRUE(g[0].fixed.empty());
  EXPECT_EQ(g[1].key, "interaction.friction");
  EXPECT_EQ(ids(runs, g[1]), (std::vector<std::string>{"d", "e"}));
  EXPECT_TRUE(group_sweeps({run("base", -1, {})}).empty());
}
