#include "app/measure_command.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "channel/impact_stage.h"
#include "io/config.h"
#include "io/post_dump.h"
#include "io/sensors_file.h"
#include "io/summary.h"
#include "sensors/frame_sensors.h"

namespace sid {

namespace fs = std::filesystem;

CLI::App* add_measure_subcommand(CLI::App& app, MeasureOptions& o) {
  CLI::App* cmd = app.add_subcommand(
      "measure",
      "run the sensor grid offline on a series of dump pairs (post/dump<N>.post + "
      "post_computes/dump_computes<N>.post of sid, LIGGGHTS or LAMMPS): sensors.h5 + summary.json");
  cmd->add_option("config", o.config,
                  "the run's configuration (species, [impact] v0, [sensors], [run] timestep)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--dumps", o.dumps, "directory holding post/ (and post_computes/)")
      ->required()
      ->check(CLI::ExistingDirectory);
  cmd->add_option("-o,--output", o.output_dir, "output directory (default: DUMPS/measure)");
  cmd->add_option("--frame", o.frame,
                  "axes of the dumps: sid (x length) or authors (x width, y length); "
                  "default: the config's [post] frame, else sid")
      ->check(CLI::IsMember({"sid", "authors"}));
  cmd->add_option("--dt", o.dt, "time step (s) (default: the config's [run] timestep)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--t0-step", o.t0_step,
                  "step of t = 0, the start of the impact, at or before the first frame (default: the "
                  "first frame's: sid's and the decks' first dump is the start)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_flag("-q,--quiet", o.quiet, "no summary line");
  return cmd;
}

namespace {

int measure(const MeasureOptions& o) {
  RunConfig cfg = load_config(o.config);
  if (!cfg.impact || !cfg.sensors)
    throw ConfigError(o.config +
                      ": sid measure needs the run's [impact] table (v0) and its sensor grid "
                      "([sensors] not disabled)");
  if (o.dt <= 0 && !cfg.timestep_given)
    throw ConfigError(o.config +
                      ": [run] timestep: missing value (or give --dt): the dumps carry steps, not "
                      "times");
  const double dt = o.dt > 0 ? o.dt : cfg.sim.dt;
  const PostAxes axes = !o.frame.empty() ? post_axes_from(o.frame)
                        : cfg.post       ? cfg.post->axes
                                         : PostAxes::kSid;
  const std::vector<std::uint64_t> steps = list_post_steps(o.dumps);
  if (steps.size() < 2)
    throw ConfigError(o.dumps +
                      ": needs at least two post/dump<N>.post files (the origin and a sample), found " +
                      std::to_string(steps.size()) + " in " + (fs::path(o.dumps) / "post").string());
  const std::uint64_t t0_step = o.t0_step >= 0 ? static_cast<std::uint64_t>(o.t0_step) : steps.front();
  if (t0_step > steps.front())
    throw ConfigError("--t0-step " + std::to_string(t0_step) + " lies after the first frame (step " +
                      std::to_string(steps.front()) + "): no sample may come before t = 0");
  const Species& base = cfg.species.front();
  // The samples' interval as the in-situ grid reports it: the first gap (the decks may change it later).
  const std::uint64_t every = steps.size() > 2 ? steps[2] - steps[1] : steps[1] - steps[0];
  bool uniform = true;
  for (std::size_t k = 2; k < steps.size(); ++k) uniform &= steps[k] - steps[k - 1] == every;

  // The first frame is the origin: the grid over the bed at the start, and the t = 0 sample.
  const GrainFrame origin = read_post_pair(o.dumps, steps.front(), axes);
  // The paper-cadence maxima at the in-situ grid's interval: its wave speed from the bed's box (the frame's).
  SensorSettings set = *cfg.sensors;
  SimulationSettings bed = cfg.sim;
  bed.domain.lo = origin.lo, bed.domain.hi = origin.hi;
  set.paper_interval_s = paper_output_interval(set, sensor_pitch(set, base.radius),
                                               impact_wave_speed(*cfg.impact, cfg.species, bed));
  FrameSensors sensors(origin, set, base.radius, impact_sensor_quanta(base, cfg.impact->v0), every, dt);
  std::size_t from_positions = 0;
  for (std::size_t k = 0; k < steps.size(); ++k) {
    GrainFrame f = k == 0 ? origin : read_post_pair(o.dumps, steps[k], axes);
    if (!f.has_contacts) {  // no local dump: contacts from positions and radii
      f.contacts = contacts_from_positions(f);
      ++from_positions;
    }
    // As the in-situ grid: time since the start, both as step x dt.
    sensors.add(f, time_since_step(steps[k], t0_step, dt));
  }
  sensors.finish();

  const fs::path out = o.output_dir.empty() ? fs::path(o.dumps) / "measure" : fs::path(o.output_dir);
  fs::create_directories(out);
  write_sensors_file((out / "sensors.h5").string(), sensors.record(), cfg.impact->v0);
  const nlohmann::json summary = {
      {"sid_version", "0.1.0"},
      {"command", "measure"},
      {"config", fs::absolute(o.config).string()},
      {"dumps", fs::absolute(o.dumps).string()},
      {"frame", axes == PostAxes::kAuthors ? "authors" : "sid"},
      {"timestep_s", dt},
      {"origin_step", steps.front()},
      {"t0_step", t0_step},
      {"samples", steps.size()},
      {"first_sample_step", steps.front()},
      {"last_sample_step", steps.back()},
      {"uniform_sampling", uniform},
      {"samples_with_contacts_from_positions", from_positions},
      {"sensors", sensors.record().results()},
  };
  write_json_atomic((out / "summary.json").string(), summary);
  if (!o.quiet)
    std::printf("sid: measured %zu samples (steps %llu..%llu, t0 at step %llu) on %d x %d sensors -> %s\n",
                steps.size(), static_cast<unsigned long long>(steps.front()),
                static_cast<unsigned long long>(steps.back()), static_cast<unsigned long long>(t0_step),
                sensors.record().geometry().columns(), sensors.record().geometry().rows(),
                out.string().c_str());
  return 0;
}

}  // namespace

int measure_command(const MeasureOptions& o) {
  try {
    return measure(o);
  } catch (const ConfigError& e) {
    std::cerr << "sid: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {  // a malformed dump is bad input too
    std::cerr << "sid: error: " << e.what() << "\n";
    return 2;
  }
}

}  // namespace sid
