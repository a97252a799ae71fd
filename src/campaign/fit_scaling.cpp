#include "campaign/fit_scaling.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <vector>

#include "campaign/student_t.h"

namespace sid {

// Only fixed-size Eigen types here: a sweep has a handful of runs, and GCC 12 warns (-Wmaybe-uninitialized)
// inside Eigen's AVX-512 kernels of dynamic-size products under -march=native.

namespace {

bool positive_finite(double v) {
  return std::isfinite(v) && v > 0;
}

double mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return s / static_cast<double>(v.size());
}

// Squared Pearson correlation of a and b, empty when either does not vary.
std::optional<double> correlation_squared(const std::vector<double>& a, const std::vector<double>& b) {
  const double ma = mean(a), mb = mean(b);
  double saa = 0, sbb = 0, sab = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    saa += (a[i] - ma) * (a[i] - ma), sbb += (b[i] - mb) * (b[i] - mb), sab += (a[i] - ma) * (b[i] - mb);
  if (!(saa > 0) || !(sbb > 0)) return std::nullopt;
  return sab * sab / (saa * sbb);
}

}  // namespace

PowerLawFit fit_power_law(std::span<const double> x, std::span<const double> y) {
  if (x.size() != y.size()) throw FitError("power-law fit: x and y differ in length");
  const int n = static_cast<int>(x.size());
  if (n < 2) throw FitError("power-law fit: needs 2 or more runs, got " + std::to_string(n));
  std::vector<double> lx(n), ly(n);
  for (int i = 0; i < n; ++i) {
    if (!positive_finite(x[i]) || !positive_finite(y[i]))
      throw FitError("power-law fit: every value must be a finite positive number (log-log)");
    lx[i] = std::log(x[i]), ly[i] = std::log(y[i]);
  }
  if (*std::max_element(lx.begin(), lx.end()) == *std::min_element(lx.begin(), lx.end()))
    throw FitError("power-law fit: the swept values are all equal");
  // ln y = c0 + b (ln x - mean ln x): centred, the normal equations are well conditioned.
  const double cx = mean(lx);
  Eigen::Matrix2d normal = Eigen::Matrix2d::Zero();
  Eigen::Vector2d rhs = Eigen::Vector2d::Zero();
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d a(1.0, lx[i] - cx);
    normal += a * a.transpose(), rhs += a * ly[i];
  }
  const Eigen::Vector2d c = normal.ldlt().solve(rhs);
  PowerLawFit f;
  f.n = n, f.exponent = c(1), f.prefactor = std::exp(c(0) - c(1) * cx);
  if (n == 2) {
    f.note = "2 runs: no degrees of freedom left for an interval";
    return f;
  }
  double ss = 0;
  for (int i = 0; i < n; ++i) ss += std::pow(c(0) + c(1) * (lx[i] - cx) - ly[i], 2);
  const Eigen::Matrix2d cov = ss / (n - 2) * normal.inverse();
  const double se = std::sqrt(std::max(0.0, cov(1, 1)));
  const double t = student_t_two_sided(kFitConfidence, n - 2);
  f.stderr_exponent = se, f.ci_low = f.exponent - t * se, f.ci_high = f.exponent + t * se;
  return f;
}

ScalingFit fit_sweep(std::span<const double> f_sim, std::span<const double> f_model,
                     std::span<const double> x) {
  const int n = static_cast<int>(f_sim.size());
  if (f_model.size() != f_sim.size() || (!x.empty() && x.size() != f_sim.size()))
    throw FitError("C_1 fit: the inputs differ in length");
  if (n < 2)
    throw FitError("C_1 fit: " + std::string(n ? "one run" : "no run") +
                   " with a measured F_m: a sweep needs 2 or more");
  std::vector<double> fs(f_sim.begin(), f_sim.end()), fitted(n);
  double sxy = 0, sxx = 0;
  for (int i = 0; i < n; ++i) {
    if (!positive_finite(f_sim[i])) throw FitError("C_1 fit: a measured F_m is not a finite positive force");
    if (!positive_finite(f_model[i]))
      throw FitError("C_1 fit: a model F_m,3D is not a finite positive force");
    sxy += f_sim[i] * f_model[i], sxx += f_model[i] * f_model[i];
  }
  ScalingFit s;
  s.n = n;
  s.c1 = sxy / sxx;  // d/dC_1 sum (F_sim - C_1 F_model)^2 = 0
  double ss_res = 0, ss_tot = 0;
  const double m = mean(fs);
  for (int i = 0; i < n; ++i) {
    fitted[i] = s.c1 * f_model[i];
    ss_res += (fs[i] - fitted[i]) * (fs[i] - fitted[i]), ss_tot += (fs[i] - m) * (fs[i] - m);
  }
  const double se = std::sqrt(ss_res / (n - 1) / sxx);
  const double t = student_t_two_sided(kFitConfidence, n - 1);
  s.c1_ci_low = s.c1 - t * se, s.c1_ci_high = s.c1 + t * se;
  s.r2_correlation = correlation_squared(fs, fitted);
  if (ss_tot > 0) s.r2_determination = 1.0 - ss_res / ss_tot;
  if (!s.r2_correlation)
    s.r2_note = ss_tot > 0 ? "F_m,3D is the same in every run: no correlation to measure"
                           : "F_sim is the same in every run: no correlation to measure";
  if (x.empty()) {
    s.exponent_note = "the swept values are not numbers";
    return s;
  }
  try {
    s.measured = fit_power_law(x, f_sim);
    s.expected = fit_power_law(x, f_model);
  } catch (const FitError& e) {
    s.measured.reset(), s.expected.reset();
    s.exponent_note = e.what();
  }
  return s;
}

}  // namespace sid
