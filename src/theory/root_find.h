#pragma once
// Bracketing root finders for the closed-form solves (cohesive overlap, loft depth, critical radius).
// Nothing here throws: a missing bracket is an empty optional, and the caller says what that means.
#include <functional>
#include <optional>

namespace sid::theory {

using ScalarFunction = std::function<double(double)>;

// Root of f in [lo, hi] by bisection, given f(lo) and f(hi) of opposite sign (or one of them zero).
// Returns nullopt when the interval does not bracket a sign change or f is not finite at an end.
// Bisection is slow but cannot leave the bracket, which matters more here than speed.
std::optional<double> bisect(const ScalarFunction& f, double lo, double hi, double rel_tol = 1e-15,
                             int max_iter = 400);

// Largest x in [lo, hi] where f crosses from > 0 to <= 0, for 0 < lo < hi: f is sampled at n log-spaced
// points (so roots spread over decades are seen), then the last such sign change is bisected.
// f(hi) must be <= 0 for a crossing to exist.
std::optional<double> last_downcrossing_log(const ScalarFunction& f, double lo, double hi,
                                            int n_samples = 2000);

// Grows hi geometrically (x factor) from start until pred(hi) holds; nullopt once hi exceeds limit.
std::optional<double> expand_until(const std::function<bool(double)>& pred, double start, double factor,
                                   double limit);

}  // namespace sid::theory
