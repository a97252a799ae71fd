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
  return std::ceil(limit / dt);
}

double core_hours(double particle_steps, double rate_per_core) {
  return particle_steps / rate_per_core / 3600.0;
}

double run_disk_bytes(double grains, int checkpoints, double dump_frames) {
  constexpr double kCheckpointPerGrain = 480.0, kDumpPerGrain = 240.0;
  return grains * (kCheckpointPerGrain * checkpoints + kDumpPerGrain * (1.0 + dump_frames));
}

}  // namespace sid
