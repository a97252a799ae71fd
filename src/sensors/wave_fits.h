#pragma once
// Wave speeds from arrival or peak times (MEASUREMENTS.md 3): least squares of position against time, refit
// once without the points whose residual exceeds two standard deviations (the authors' procedure).
#include <vector>

namespace sid {

struct SpeedFit {
  double speed = 0, stderr_speed = 0;  // m/s: the slope and its standard error
  int points = 0, dropped = 0;         // used in the final fit; dropped as outliers
  bool ok() const { return points >= 3 && speed > 0; }
};

// Points (t_k, x_k); times < 0 (not detected) are skipped.
SpeedFit fit_speed(const std::vector<double>& t, const std::vector<double>& x);

}  // namespace sid
