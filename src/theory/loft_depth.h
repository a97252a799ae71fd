#pragma once
// The loft balance of the paper (eq. 12): the vertical share of the wavefront force against the overburden,
//   mu sin(theta) (F_m,3D - (F_c,m - F_c,0)) = (phi pi R^2 z + (4/3) pi R^3) rho g,
// with F_c = k_c A_c(delta), delta_m = (F_m/k)^{2/3}, delta_0(z) from eq. 4 (PHYSICS.md V11). Solved for the
// loft depth z_LD at a given R, and at z = 0 for the critical radius R_c. Depths are metres below the
// surface.
#include <optional>
#include <string>

#include "theory/parameters.h"

namespace sid::theory {

// Which terms of eq. 12 are kept. The default is the equation as printed; the two switches reproduce the
// paper's own tables: its g rows drop the self-weight, its R_c column drops cohesion (docs/theory.md).
struct LoftConvention {
  bool self_weight = true;  // (4/3) pi R^3 rho g on the right side
  bool cohesion = true;     // F_c,m - F_c,0 on the left side
};

// Both sides of eq. 12 at one depth [N, m].
struct LoftBalance {
  double wavefront_force = 0;   // F_m,3D, eq. 11
  double overlap_max = 0;       // delta_m = (F_m / k)^{2/3}
  double overlap_initial = 0;   // delta_0(z), eq. 4
  double cohesion_max = 0;      // F_c,m = k_c A(delta_m)
  double cohesion_initial = 0;  // F_c,0 = k_c A(delta_0)
  double lift = 0;              // mu sin(theta) (F_m - (F_c,m - F_c,0))
  double overburden = 0;        // phi pi R^2 z rho g
  double self_weight = 0;       // (4/3) pi R^3 rho g, or 0 when the convention drops it
  double residual() const { return lift - overburden - self_weight; }
};

LoftBalance loft_balance(const Parameters& p, double depth, LoftConvention convention = {});

// A solve's answer: the root in metres, or why there is none.
struct Solution {
  std::optional<double> value;
  std::string reason;  // empty when value is set
};

// Deepest z >= 0 where the lift still exceeds the load (residual > 0 above it, <= 0 below).
Solution loft_depth(const Parameters& p, LoftConvention convention = {});
// Largest R that lofts at the surface (eq. 12 at z = 0, solved for R with everything else fixed).
Solution critical_radius(const Parameters& p, LoftConvention convention = {});

}  // namespace sid::theory
