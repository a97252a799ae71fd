#pragma once
// Virtual sensors (MEASUREMENTS.md 2): lateral columns along the channel x depth rows hanging from the grain
// line, over the full width. Columns are the slab decomposition's columns (x_lo + k pitch, the last one
// shorter), so a column is whole on one rank and its sums need no message. Rows run from the grain line
// down with the same pitch; the last row is stretched to the floor (the authors' harvest).
#include <cstdint>
#include <vector>

#include "core/particle_store.h"
#include "core/vec3.h"
#include "sensors/sensor_settings.h"

namespace sid {

class SensorGeometry {
 public:
  SensorGeometry() = default;
  // Columns [x_lo + k pitch) up to x_hi; rows from grain_line down to floor.
  SensorGeometry(double x_lo, double x_hi, double floor, double grain_line, double pitch);
  int columns() const { return static_cast<int>(x_edges_.size()) - 1; }
  int rows() const { return static_cast<int>(z_edges_.size()) - 1; }
  int sensors() const { return columns() * rows(); }
  double x_edge(int c) const { return x_edges_[c]; }  // column c spans [x_edge(c), x_edge(c + 1))
  double z_edge(int r) const { return z_edges_[r]; }  // row r spans [z_edge(r + 1), z_edge(r)) (downward)
  double pitch() const { return pitch_; }
  double grain_line() const { return z_edges_.front(); }
  // Sensor index column * rows() + row holding a grain at x with radius r, or -1.
  int sensor_of(const Vec3& x, double r, SensorMembership rule) const;
  int column_of_index(int s) const { return s / rows(); }
  int row_of_index(int s) const { return s % rows(); }
  double volume(int s, double width) const;  // m^3

 private:
  std::vector<double> x_edges_, z_edges_;
  double pitch_ = 0;
};

// The grain line: the mean over cell x cell surface cells (in x and y) of the highest sphere top z + r.
// Returns the per-cell maxima of this rank's grains ([cx * ny + cy], -inf where empty), to be reduced with
// a max over ranks and averaged by grain_line_from_cells.
std::vector<double> surface_cell_tops(const ParticleStore& s, double x_lo, double x_hi, double y_lo,
                                      double y_hi, double cell);
double grain_line_from_cells(const std::vector<double>& tops);

// Fixed-point quanta of the summed quantities: a sensor's sums are integers, so they do not depend on the
// order the grains are visited in (the same bits on any rank count).
struct SensorQuanta {
  double force = 0, speed = 0, stress = 0, overlap = 0, volume = 0;
};
SensorQuanta sensor_quanta(double radius, double force_scale, double speed_scale);

// What a sample measures per sensor: the means over its member grains.
struct SensorSample {
  std::int32_t count = 0;
  double force_abs = 0;            // mean |F| (N)
  Vec3 force = Vec3::Zero();       // mean F (N)
  Vec3 velocity = Vec3::Zero();    // mean v (m/s)
  double speed = 0;                // mean |v| (m/s)
  std::array<double, 6> stress{};  // mean per-grain stress xx yy zz xy xz yz (Pa m^3)
  double overlap = 0;              // mean per-grain overlap (m)
  double coordination = 0;         // mean particle-particle contacts per grain
  double packing = 0;              // member sphere volume / sensor volume
};

// Per-grain contact sums of one force pass (store-indexed, owned grains): particle-particle overlap sum
// and count, and the pair part of the per-grain virial, 1/2 sum (x_i - x_j) (x) F_ij (LIGGGHTS stress/atom).
struct GrainContactSums {
  std::vector<double> overlap_sum;
  std::vector<std::int32_t> contacts;
  std::vector<std::array<double, 6>> virial;
  void reset(std::size_t n);
};

// The samples of the sensors of columns [c_begin, c_end) from the owned grains at the end of a step (the
// driver's movers left out).
std::vector<SensorSample> sample_sensors(const ParticleStore& s, const GrainContactSums& cs,
                                         const SensorGeometry& g, SensorMembership rule, int c_begin,
                                         int c_end, double width, const SensorQuanta& q);

}  // namespace sid
