#include "campaign/campaign_cost.h"

#include <cmath>
#include <numbers>

namespace sid {

double grains_in_channel(double length_R, double width_R, double height_R, double phi) {
  return phi * length_R * width_R * height_R / (4.0 * std::numbers::pi / 3.0);
}

double impact_steps(std::uint64_t steps, double max_time, double dt, double length_m, double height_m,
                    double v0, double g) {
  if (steps > 0) return static_cast<double>(steps);
  const double limit = max_time > 0 ? max_time : 3.0 * length_m / v0 + 10.0 * std::sqrt(2.0 * height_m / g);
  return std::ceil(limit / dt - 1e-9);  // 0.004 / 1e-6 is 4000.0000000000005 in binary: 4000 steps
}

double core_hours(double particle_steps, double rate_per_core) {
  return particle_steps / rate_per_core / 3600.0;
}

double run_disk_bytes(double grains, int checkpoints, double dump_frames) {
  constexpr double kCheckpointPerGrain = 480.0, kDumpPerGrain = 240.0;
  return grains * (kCheckpointPerGrain * checkpoints + kDumpPerGrain * (1.0 + dump_frames));
}

double results_disk_bytes(double sensor_columns, double sensor_rows) {
  constexpr double kPerSensor = 13 * 8.0, kSensorLayout = 12.5e3, kSummaryAndThermo = 30e3;
  return sensor_columns * sensor_rows * kPerSensor + kSensorLayout + kSummaryAndThermo;
}

double crossing_steps(double pitch, double wave_speed, double dt) {
  return pitch / wave_speed / dt;
}

std::uint64_t scaled_cadence(std::uint64_t base_steps, double base_crossing, double run_crossing) {
  const double n = std::round(static_cast<double>(base_steps) * run_crossing / base_crossing);
  return n < 1 ? 1 : static_cast<std::uint64_t>(n);
}

double slab_efficiency(double grains, int ranks, double face_grains, double comm_grains) {
  if (ranks <= 1) return 1.0;  // one rank: no faces, no messages
  const double own = grains / ranks;
  return own / (own + face_grains + comm_grains);
}

double halo_face_grains(double grains, double length, double halo) {
  return grains * halo / length;
}

int ranks_for_run(double grains, double face_grains, double comm_grains, double min_efficiency,
                  int max_ranks) {
  int p = 1;
  while (2 * p <= max_ranks && slab_efficiency(grains, 2 * p, face_grains, comm_grains) >= min_efficiency)
    p *= 2;
  return p;
}

}  // namespace sid
