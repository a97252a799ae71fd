#include "sensors/sensor_grid.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sid {

SensorGeometry::SensorGeometry(double x_lo, double x_hi, double floor, double grain_line, double pitch)
    : pitch_(pitch) {
  // The slab columns' rule (decomposition/slab_decomposition.h): x_lo + k pitch, the last edge exactly x_hi.
  const int nc = std::max(1, static_cast<int>(std::ceil((x_hi - x_lo) / pitch - 1e-9)));
  for (int k = 0; k < nc; ++k) x_edges_.push_back(x_lo + k * pitch);
  x_edges_.push_back(x_hi);
  const int nr = std::max(1, static_cast<int>(std::floor((grain_line - floor) / pitch)));
  for (int k = 0; k < nr; ++k) z_edges_.push_back(grain_line - k * pitch);
  z_edges_.push_back(floor);  // the last row stretched to the floor
}

int SensorGeometry::sensor_of(const Vec3& x, double r, SensorMembership rule) const {
  if (x[0] < x_edges_.front() || x[0] >= x_edges_.back() || x[2] >= z_edges_.front() ||
      x[2] < z_edges_.back())
    return -1;
  int c = std::min(columns() - 1, static_cast<int>((x[0] - x_edges_.front()) / pitch_));
  int row = std::min(rows() - 1, static_cast<int>((z_edges_.front() - x[2]) / pitch_));
  // The edges decide, not the division's rounding (the slab owning a grain agrees on its column).
  while (c > 0 && x[0] < x_edges_[c]) --c;
  while (c + 1 < columns() && x[0] >= x_edges_[c + 1]) ++c;
  while (row > 0 && x[2] >= z_edges_[row]) --row;
  while (row + 1 < rows() && x[2] < z_edges_[row + 1]) ++row;
  if (rule == SensorMembership::kWhole) {
    if (x[0] - x_edges_[c] < r || x_edges_[c + 1] - x[0] < r) return -1;
    if (z_edges_[row] - x[2] < r || x[2] - z_edges_[row + 1] < r) return -1;
  }
  return c * rows() + row;
}

double SensorGeometry::volume(int s, double width) const {
  const int c = column_of_index(s), r = row_of_index(s);
  return (x_edges_[c + 1] - x_edges_[c]) * (z_edges_[r] - z_edges_[r + 1]) * width;
}

std::vector<double> surface_cell_tops(const ParticleStore& s, double x_lo, double x_hi, double y_lo,
                                      double y_hi, double cell) {
  const int nx = std::max(1, static_cast<int>(std::floor((x_hi - x_lo) / cell)));
  const int ny = std::max(1, static_cast<int>(std::floor((y_hi - y_lo) / cell)));
  std::vector<double> top(static_cast<std::size_t>(nx) * ny, -std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < s.n_owned(); ++i) {
    const int cx = std::clamp(static_cast<int>((s.x[i][0] - x_lo) / cell), 0, nx - 1);
    const int cy = std::clamp(static_cast<int>((s.x[i][1] - y_lo) / cell), 0, ny - 1);
    double& t = top[static_cast<std::size_t>(cx) * ny + cy];
    t = std::max(t, s.x[i][2] + s.radius[i]);
  }
  return top;
}

double grain_line_from_cells(const std::vector<double>& tops) {
  double sum = 0;
  int n = 0;
  for (double t : tops)
    if (std::isfinite(t)) sum += t, ++n;
  return n > 0 ? sum / n : 0.0;
}

SensorQuanta sensor_quanta(double radius, double force_scale, double speed_scale) {
  const double unit = std::ldexp(1.0, -40);  // 2^-40 of each scale: ~1e-12 resolution, 2^22 x range
  SensorQuanta q;
  q.force = unit * force_scale;
  q.speed = unit * speed_scale;
  q.stress = unit * force_scale * radius;
  q.overlap = unit * radius;
  q.volume = unit * radius * radius * radius;
  return q;
}

void GrainContactSums::reset(std::size_t n) {
  overlap_sum.assign(n, 0.0);
  contacts.assign(n, 0);
  virial.assign(n, std::array<double, 6>{});
}

namespace {

std::int64_t quantum_count(double v, double q) {
  return std::llround(v / q);
}

struct Sums {  // per sensor, in quanta
  std::int64_t n = 0, fabs = 0, f[3] = {0, 0, 0}, v[3] = {0, 0, 0}, speed = 0, stress[6] = {0, 0, 0, 0, 0, 0},
               overlap = 0, contacts = 0, volume = 0;
};

}  // namespace

std::vector<SensorSample> sample_sensors(const ParticleStore& s, const GrainContactSums& cs,
                                         const SensorGeometry& g, SensorMembership rule, int c_begin,
                                         int c_end, double width, const SensorQuanta& q) {
  const int first = c_begin * g.rows(), count = (c_end - c_begin) * g.rows();
  std::vector<Sums> sums(static_cast<std::size_t>(std::max(0, count)));
  for (std::size_t i = 0; i < s.n_owned(); ++i) {
    // The driver's sliding grains are the machine, not the bed (and their contacts are recorded one-sided,
    // by the free grain's owner only: their sums would depend on the slab faces).
    if (s.mover(i)) continue;
    const int k = g.sensor_of(s.x[i], s.radius[i], rule) - first;
    if (k < 0 || k >= count) continue;
    Sums& a = sums[k];
    const Vec3& f = s.f[i];
    const Vec3& v = s.v[i];
    ++a.n;
    a.fabs += quantum_count(f.norm(), q.force);
    a.speed += quantum_count(v.norm(), q.speed);
    for (int d = 0; d < 3; ++d) {
      a.f[d] += quantum_count(f[d], q.force);
      a.v[d] += quantum_count(v[d], q.speed);
    }
    // LIGGGHTS stress/atom: -(m v (x) v + 1/2 sum_j (x_i - x_j) (x) F_ij), components xx yy zz xy xz yz.
    const double m = s.mass[i];
    const double kin[6] = {m * v[0] * v[0], m * v[1] * v[1], m * v[2] * v[2],
                           m * v[0] * v[1], m * v[0] * v[2], m * v[1] * v[2]};
    for (int c = 0; c < 6; ++c) a.stress[c] += quantum_count(-(kin[c] + cs.virial[i][c]), q.stress);
    // A grain's overlap: the mean over its particle-particle contacts (0 without one), as the authors'.
    if (cs.contacts[i] > 0) a.overlap += quantum_count(cs.overlap_sum[i] / cs.contacts[i], q.overlap);
    a.contacts += cs.contacts[i];
    const double r = s.radius[i];
    a.volume += quantum_count(4.0 / 3.0 * M_PI * r * r * r, q.volume);
  }
  std::vector<SensorSample> out(sums.size());
  for (std::size_t k = 0; k < sums.size(); ++k) {
    const Sums& a = sums[k];
    SensorSample& o = out[k];
    o.count = static_cast<std::int32_t>(a.n);
    o.packing = static_cast<double>(a.volume) * q.volume / g.volume(first + static_cast<int>(k), width);
    if (a.n == 0) continue;
    const double n = static_cast<double>(a.n);
    o.force_abs = static_cast<double>(a.fabs) * q.force / n;
    o.speed = static_cast<double>(a.speed) * q.speed / n;
    for (int d = 0; d < 3; ++d) {
      o.force[d] = static_cast<double>(a.f[d]) * q.force / n;
      o.velocity[d] = static_cast<double>(a.v[d]) * q.speed / n;
    }
    for (int c = 0; c < 6; ++c) o.stress[c] = static_cast<double>(a.stress[c]) * q.stress / n;
    o.overlap = static_cast<double>(a.overlap) * q.overlap / n;
    o.coordination = static_cast<double>(a.contacts) / n;
  }
  return out;
}

}  // namespace sid
