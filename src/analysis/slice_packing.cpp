#include "analysis/slice_packing.h"

#include <algorithm>
#include <cmath>

namespace sid {

double sphere_slice_volume(double zc, double r, double a, double b) {
  // Integral of pi (r^2 - (z - zc)^2) dz over [a, b] clipped to the sphere.
  const double lo = std::max(a, zc - r) - zc, hi = std::min(b, zc + r) - zc;
  if (hi <= lo) return 0.0;
  auto F = [r](double u) { return r * r * u - u * u * u / 3.0; };
  return M_PI * (F(hi) - F(lo));
}

SliceProfile slice_packing(const std::vector<Vec3>& x, const std::vector<double>& r, double x_lo, double x_hi,
                           double width, double z0, double z_top, double bin, double z_lo, double z_hi) {
  SliceProfile p;
  p.z0 = z0;
  p.bin = bin;
  const int nb = std::max(1, static_cast<int>(std::ceil((z_top - z0) / bin)));
  std::vector<double> solid(nb, 0.0);
  double solid_window = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (x[i][0] < x_lo || x[i][0] >= x_hi) continue;
    const double zc = x[i][2];
    const int k0 = std::max(0, static_cast<int>(std::floor((zc - r[i] - z0) / bin)));
    const int k1 = std::min(nb - 1, static_cast<int>(std::floor((zc + r[i] - z0) / bin)));
    for (int k = k0; k <= k1; ++k)
      solid[k] += sphere_slice_volume(zc, r[i], z0 + k * bin, z0 + (k + 1) * bin);
    solid_window += sphere_slice_volume(zc, r[i], z_lo, z_hi);
  }
  const double area = (x_hi - x_lo) * width;
  p.phi.resize(nb);
  for (int k = 0; k < nb; ++k) p.phi[k] = solid[k] / (area * bin);
  p.phi_window = z_hi > z_lo ? solid_window / (area * (z_hi - z_lo)) : 0.0;
  return p;
}

double surface_height(const std::vector<Vec3>& x, const std::vector<double>& r, double x_lo, double x_hi,
                      double fraction) {
  std::vector<double> tops;
  for (std::size_t i = 0; i < x.size(); ++i)
    if (x[i][0] >= x_lo && x[i][0] < x_hi) tops.push_back(x[i][2] + r[i]);
  if (tops.empty()) return 0.0;
  const std::size_t k = std::min(tops.size() - 1, static_cast<std::size_t>(fraction * (tops.size() - 1)));
  std::nth_element(tops.begin(), tops.begin() + k, tops.end());
  return tops[k];
}

}  // namespace sid
