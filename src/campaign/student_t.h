#pragma once
// Student's t distribution for confidence intervals of least-squares fits (a few runs per sweep, so the
// normal 1.96 would be far too narrow). Pure, standard library only.

namespace sid {

// Regularized incomplete beta function I_x(a, b), a, b > 0, 0 <= x <= 1 (continued fraction, Lentz).
double regularized_incomplete_beta(double a, double b, double x);

// P(T <= t) for T ~ Student t with dof > 0 degrees of freedom.
double student_t_cdf(double t, double dof);

// The two-sided quantile: t such that P(|T| <= t) = level (0 < level < 1), e.g. 12.706 for level 0.95 and
// 1 degree of freedom. Throws std::invalid_argument for dof <= 0 or a level outside (0, 1).
double student_t_two_sided(double level, double dof);

}  // namespace sid
