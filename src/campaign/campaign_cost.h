#pragma once
// What a campaign costs before it runs: grains of a bed from its size and packing, steps of a run, particle-
// steps, core-hours at a measured rate, and disk. Pure; the inputs come from the configs and measured runs.
#include <cstdint>

namespace sid {

// Grains in a channel of L x W x H radii at packing fraction phi (monodisperse: phi L W H / (4 pi / 3)).
double grains_in_channel(double length_R, double width_R, double height_R, double phi);

// Steps of an impact run: [run] steps when given, else its simulated-time limit over dt; the default limit is
// [impact] max_time's, 3 L / v0 + 10 sqrt(2 H / g) (an upper bound: the run usually ends when the grains
// land).
double impact_steps(std::uint64_t steps, double max_time, double dt, double length_m, double height_m,
                    double v0, double g);

// Core-hours of `particle_steps` at `rate` particle-steps per second per core.
double core_hours(double particle_steps, double rate_per_core);

// Bytes a run leaves on disk: its checkpoints (the final one; with [run] checkpoint_every the newest
// checkpoint_keep) at ~480 B per grain with its contact histories, final.dump at ~240 B per grain, and the
// trajectory frames (measured on the example campaign's 1 421-grain bed after an impact).
double run_disk_bytes(double grains, int checkpoints, double dump_frames);

}  // namespace sid
