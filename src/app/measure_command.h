#pragma once
// `sid measure CONFIG --dumps DIR`: the sensor grid of `sid run` offline, on a series of the decks' dump
// pairs (sid's, LIGGGHTS', LAMMPS'): the same sensors.h5 and summary.json `sensors` as the in-situ grid.
#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>

namespace sid {

struct MeasureOptions {
  std::string config;         // the run's config: species, [impact] v0, [sensors], [run] timestep
  std::string dumps;          // the directory holding post/ and post_computes/
  std::string output_dir;     // default: <dumps>/measure
  std::string frame;          // sid | authors; default: the config's [post] frame, else sid
  double dt = 0;              // s; 0 = the config's [run] timestep
  std::int64_t t0_step = -1;  // the step of t = 0; -1 = the first frame's
  bool quiet = false;
};

CLI::App* add_measure_subcommand(CLI::App& app, MeasureOptions& opt);
int measure_command(const MeasureOptions& opt);

}  // namespace sid
