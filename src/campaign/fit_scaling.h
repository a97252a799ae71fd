#pragma once
// The paper's fit of eq. 11 to a sweep's measured wavefront forces (the goodness-of-fit table): C_1 by least
// squares through the origin, its r^2, and the free power law of F_m against the swept parameter with a t
// confidence interval. Pure (Eigen): the caller supplies F_sim and the model F_m,3D with C_1 = 1 per run.
#include <optional>
#include <span>
#include <stdexcept>
#include <string>

namespace sid {

struct FitError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The two-sided confidence level of every interval (95 %).
inline constexpr double kFitConfidence = 0.95;

// ln y = ln a + b ln x by least squares over n points, with b's interval from the t distribution with n - 2
// degrees of freedom (none for n = 2: ci is empty and note says why).
struct PowerLawFit {
  int n = 0;
  double exponent = 0;   // b
  double prefactor = 0;  // a
  std::optional<double> stderr_exponent, ci_low, ci_high;
  std::string note;  // why there is no interval
};
// Throws FitError for fewer than 2 points, an x or y that is not a finite positive number, or all x equal.
PowerLawFit fit_power_law(std::span<const double> x, std::span<const double> y);

struct ScalingFit {
  int n = 0;
  // C_1 = argmin sum (F_sim - C_1 F_model)^2 = sum F_sim F_model / sum F_model^2 (the paper: "minimizing
  // F_sim - C_1 F_m"); its interval from the residuals, t with n - 1 degrees of freedom.
  double c1 = 0;
  std::optional<double> c1_ci_low, c1_ci_high;
  // The paper's "r^2 correlation coefficient of the fit": the squared Pearson correlation of F_sim with the
  // fitted C_1 F_model (C_1 cancels). Undefined when either is the same in every run (then note says so).
  std::optional<double> r2_correlation;
  // The coefficient of determination of the same fit, 1 - sum (F_sim - C_1 F_model)^2 / sum (F_sim - mean)^2
  // (MATLAB's rsquare); it can be negative when the line through the origin misses the mean.
  std::optional<double> r2_determination;
  std::string r2_note;
  // F_sim against the swept value (measured), and F_model against it (the exponent eq. 11 expects over the
  // same values: 6/5 for v0, 2/5 for E, 3/5 for rho, 2 for R). Empty when the swept value is no positive
  // number or the fit is impossible; exponent_note says why.
  std::optional<PowerLawFit> measured, expected;
  std::string exponent_note;
};

// Every F must be finite and > 0 (a run without a measured F_m is left out before this). Throws FitError
// for fewer than 2 runs or a force that is not positive. x is empty when the swept value is not numeric.
ScalingFit fit_sweep(std::span<const double> f_sim, std::span<const double> f_model,
                     std::span<const double> x);

}  // namespace sid
