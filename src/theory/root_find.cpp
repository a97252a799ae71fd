#include "theory/root_find.h"

#include <cmath>
#include <vector>

namespace sid::theory {

std::optional<double> bisect(const ScalarFunction& f, double lo, double hi, double rel_tol, int max_iter) {
  double flo = f(lo), fhi = f(hi);
  if (!std::isfinite(flo) || !std::isfinite(fhi)) return std::nullopt;
  if (flo == 0.0) return lo;
  if (fhi == 0.0) return hi;
  if ((flo > 0) == (fhi > 0)) return std::nullopt;
  for (int i = 0; i < max_iter; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;  // the interval is one ulp wide
    const double fm = f(mid);
    if (!std::isfinite(fm)) return std::nullopt;
    if (fm == 0.0) return mid;
    if ((fm > 0) == (flo > 0)) {
      lo = mid;
      flo = fm;
    } else {
      hi = mid;
    }
    if (hi - lo <= rel_tol * std::max(std::abs(lo), std::abs(hi))) break;
  }
  return 0.5 * (lo + hi);
}

std::optional<double> last_downcrossing_log(const ScalarFunction& f, double lo, double hi, int n_samples) {
  if (!(lo > 0) || !(hi > lo) || n_samples < 2) return std::nullopt;
  const double step = std::log(hi / lo) / (n_samples - 1);
  std::vector<double> x(n_samples), fx(n_samples);
  for (int i = 0; i < n_samples; ++i) {
    x[i] = (i == n_samples - 1) ? hi : lo * std::exp(step * i);
    fx[i] = f(x[i]);
    if (!std::isfinite(fx[i])) return std::nullopt;
  }
  if (fx.back() > 0) return std::nullopt;
  for (int i = n_samples - 2; i >= 0; --i)
    if (fx[i] > 0) return bisect(f, x[i], x[i + 1]);
  return std::nullopt;
}

std::optional<double> expand_until(const std::function<bool(double)>& pred, double start, double factor,
                                   double limit) {
  for (double x = start; x <= limit; x *= factor)
    if (pred(x)) return x;
  return std::nullopt;
}

}  // namespace sid::theory
