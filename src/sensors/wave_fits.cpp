#include "sensors/wave_fits.h"

#include <cmath>

namespace sid {

namespace {

struct Line {
  double slope = 0, icpt = 0, se = 0, sigma = 0;
  int n = 0;
};

Line least_squares(const std::vector<double>& t, const std::vector<double>& x, const std::vector<char>& use) {
  Line l;
  double st = 0, sx = 0, stt = 0, stx = 0;
  for (std::size_t k = 0; k < t.size(); ++k)
    if (use[k]) ++l.n, st += t[k], sx += x[k], stt += t[k] * t[k], stx += t[k] * x[k];
  if (l.n < 2) return l;
  const double n = l.n, den = n * stt - st * st;
  if (!(den > 0)) return l;
  l.slope = (n * stx - st * sx) / den;
  l.icpt = (sx - l.slope * st) / n;
  double ss = 0;
  for (std::size_t k = 0; k < t.size(); ++k)
    if (use[k]) ss += std::pow(x[k] - l.icpt - l.slope * t[k], 2);
  if (l.n > 2) {
    l.sigma = std::sqrt(ss / (n - 2));
    l.se = l.sigma / std::sqrt(stt - st * st / n);
  }
  return l;
}

}  // namespace

SpeedFit fit_speed(const std::vector<double>& t, const std::vector<double>& x) {
  std::vector<char> use(t.size());
  for (std::size_t k = 0; k < t.size(); ++k) use[k] = t[k] >= 0 && std::isfinite(t[k]);
  Line l = least_squares(t, x, use);
  SpeedFit f;
  if (l.n > 2 && l.sigma > 0) {  // the refit without residuals beyond 2 sigma
    for (std::size_t k = 0; k < t.size(); ++k)
      if (use[k] && std::abs(x[k] - l.icpt - l.slope * t[k]) > 2 * l.sigma) use[k] = 0, ++f.dropped;
    if (f.dropped > 0) l = least_squares(t, x, use);
  }
  f.speed = l.slope;
  f.stderr_speed = l.se;
  f.points = l.n;
  return f;
}

}  // namespace sid
