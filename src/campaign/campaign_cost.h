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

// Bytes of a run's results: sensors.h5 (13 arrays of 8 B per sensor and ~12.5 kB of layout, measured on
// 120- and 2 952-sensor grids) plus summary.json and thermo.csv (~30 kB).
double results_disk_bytes(double sensor_columns, double sensor_rows);

// Steps the wave front takes to cross one sensor: pitch / wave speed / dt (the sensors sample 10 times in
// it).
double crossing_steps(double pitch, double wave_speed, double dt);

// An output interval given in steps for the campaign's base run, for a run whose crossing takes
// `run_crossing` steps instead of `base_crossing`: the same number of crossings, at least 1 step.
std::uint64_t scaled_cadence(std::uint64_t base_steps, double base_crossing, double run_crossing);

// docs/scaling.md's model of x slabs: a rank does its N / P grains plus the halo faces' duplicated work
// (`face_grains`, ~900 for the paper's 16 R x 160 R section) plus the messages (`comm_grains`, ~30 us at
// 0.16 us per grain-step = 190); the efficiency is (N / P) / (N / P + face + comm).
double slab_efficiency(double grains, int ranks, double face_grains, double comm_grains);

// Grains in one halo face of a channel of `grains` over `length`: a slab `halo` thick (the pair cutoff
// 2 R_max + the skin, 2.5 R for one species) over the whole section.
double halo_face_grains(double grains, double length, double halo);

// Ranks per run: the largest power of two whose modelled efficiency stays >= `min_efficiency`, at most
// `max_ranks` (two 2 R sensor columns per slab: L / 4R), at least 1.
int ranks_for_run(double grains, double face_grains, double comm_grains, double min_efficiency,
                  int max_ranks);

}  // namespace sid
