#include "app/run_command.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "app/command_errors.h"
#include "app/exchange_setup.h"
#include "app/impact_assessment.h"
#include "app/impact_dilation.h"
#include "app/initial_conditions.h"
#include "app/post_dumps.h"
#include "app/run_directory.h"
#include "app/run_outputs.h"
#include "app/start_state.h"
#include "channel/impact_stage.h"
#include "engine/runner.h"
#include "engine/stop_signal.h"
#include "engine/timed_stage.h"
#include "io/config_diff.h"
#include "io/liggghts_export.h"
#include "io/sensors_file.h"

namespace sid {

namespace {

namespace fs = std::filesystem;

// `sid export-liggghts`: the prepared initial state as a LIGGGHTS bed + deck, instead of running it.
int export_instead(const RunOptions& opt, const RunConfig& cfg, const Simulation& sim, Communicator& cm) {
  if (cm.size() > 1) throw ConfigError("sid export-liggghts runs on one rank");
  export_liggghts(opt.export_liggghts, cfg, sim);
  if (!opt.quiet)
    std::printf("sid: wrote %s/bed.data and %s/in.sid (run: cd %s && liggghts -in in.sid)\n",
                opt.export_liggghts.c_str(), opt.export_liggghts.c_str(), opt.export_liggghts.c_str());
  if (!opt.quiet && cfg.impact)
    std::printf(
        "sid: and %s/in.impact: the [impact] run with the decks' dump pair in post/ and "
        "post_computes/ (liggghts -in in.impact; -var end_step N to stop at sid's end step)\n",
        opt.export_liggghts.c_str());
  return 0;
}

// The run's one stage: the impact experiment of an [impact] table, else [run] steps of plain stepping.
std::unique_ptr<Stage> run_stage(const RunConfig& cfg, const Simulation& sim, Communicator& cm,
                                 MPI_Comm comm) {
  if (!cfg.impact) return std::make_unique<TimedStage>("run", sim, cfg.steps);
  auto impact = std::make_unique<ImpactStage>(*cfg.impact, sim, cm, cfg.species, cfg.steps, cfg.sensors);
  if (cfg.impact->dilation) {
    const double r = cfg.species.front().radius;
    const double bin = cfg.sensors ? sensor_pitch(*cfg.sensors, r) : 4.0 * r;  // the sensor rows
    impact->set_packing_probe(
        [comm, r, bin](const Simulation& s) { return measure_depth_packing(s, comm, r, bin); });
  }
  return impact;
}

// Keys a resume may change without --accept-changes: how long and how often to save, not what is simulated.
bool free_on_resume(const std::string& key) {
  return key == "run.steps" || key == "run.progress_seconds" || key == "run.checkpoint_every" ||
         key == "run.checkpoint_keep";
}

// A resume runs the checkpoint's physics: RUN/config.toml edited since is refused (or, when accepted, the
// changes are returned for the summary). The checkpoint keeps its own copy of the configuration.
nlohmann::json check_resume_config(const std::string& config_path, const StartState& start, bool accept) {
  std::ifstream in(config_path);
  const std::string now((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::vector<ConfigChange> changes;
  try {
    changes = diff_config_text(start.meta.config_text, now);
  } catch (const std::invalid_argument& e) {
    throw ConfigError(start.checkpoint + ": " + e.what());
  }
  nlohmann::json record = nlohmann::json::array();
  std::string list;
  for (const auto& c : changes) {
    if (free_on_resume(c.key)) continue;
    record.push_back({{"key", c.key}, {"checkpoint", c.before}, {"config", c.after}});
    list += "\n  " + c.key + ": " + c.before + " (checkpoint) -> " + c.after + " (config.toml)";
  }
  if (!list.empty() && !accept)
    throw ConfigError(config_path + " differs from the configuration its checkpoint " + start.checkpoint +
                      " ran with:" + list +
                      "\nrestore config.toml, or apply the changes with --resume ... --accept-changes "
                      "(recorded in summary.json), or start a new run");
  return record;
}

}  // namespace

int run_command(const RunOptions& opt, MPI_Comm comm) {
  return run_reporting_errors(comm, [&]() -> int {
    int rank = 0;
    MPI_Comm_rank(comm, &rank);
    const bool root = rank == 0, quiet = opt.quiet || !root, resuming = !opt.resume.empty();
    const std::string config_path = resuming ? (fs::path(opt.resume) / "config.toml").string() : opt.config;
    if (resuming && !fs::exists(config_path))
      throw ConfigError(opt.resume + ": not a sid run directory (no config.toml)");
    RunConfig cfg = load_config(config_path);  // every rank parses the same file and fails the same way
    if (opt.steps >= 0) cfg.steps = static_cast<std::uint64_t>(opt.steps);
    if (cfg.species_defaulted && root && !resuming)
      std::cerr << "sid: note: " << config_path << " has no [[species]]: the grains are the paper's base "
                << "material (R 1.25 mm, E 5 MPa, rho 2500 kg/m^3; `sid schema` lists the defaults)\n";
    const fs::path out = resuming                 ? fs::path(opt.resume)
                         : opt.output_dir.empty() ? fs::path(fs::path(opt.config).stem().string())
                                                  : fs::path(opt.output_dir);
    if (!resuming && opt.export_liggghts.empty()) refuse_earlier_run(out, opt.overwrite, comm);
    StopSignalScope stop_signals;  // a SIGTERM / SIGUSR1 / SIGINT becomes a checkpoint at a step boundary
    StartState start = read_run_start(cfg, resuming ? out.string() : std::string(), comm);
    if (!quiet && !resuming && !start.geometry.source.empty())
      std::cout << "sid: the bed's channel: " << describe_bed_geometry(cfg, start.geometry) << "\n";
    const nlohmann::json changes =
        resuming ? check_resume_config(config_path, start, opt.accept_changes) : nlohmann::json::array();
    if (!changes.empty() && root)
      std::cerr << "sid: resuming with " << changes.size() << " change(s) to the checkpoint's configuration "
                << "(--accept-changes): " << changes.dump() << "\n";
    if (!cfg.skin_given) cfg.sim.skin = 0.5 * start.r_max;
    Simulation sim(cfg.sim, MaterialTable(cfg.species, cfg.interaction));
    // Slabs along x, one per rank; faces snap to columns one pair cutoff + skin wide.
    const std::unique_ptr<DomainExchange> exchange = make_exchange(comm, cfg, cfg.sim.domain, start.r_max);
    sim.set_exchange(exchange.get());
    Communicator& cm = exchange->comm();
    place_run_start(sim, *exchange, start, cfg);
    release_start_particles(start);
    if (resuming && !cfg.impact && cfg.steps <= sim.counters().step)
      throw ConfigError("the run in " + out.string() + " is already at step " +
                        std::to_string(sim.counters().step) + " (its checkpoint); --steps " +
                        std::to_string(cfg.steps) + " would do nothing: give the new total, larger than " +
                        std::to_string(sim.counters().step));
    if (!resuming) apply_sets(cfg, sim, cm);  // a resumed run already carries their effect
    if (!opt.export_liggghts.empty()) return export_instead(opt, cfg, sim, cm);
    if (cfg.impact && cfg.impact_speed <= 0) cfg.impact_speed = cfg.impact->v0;  // the contact time at v0
    const std::string warn = check_start_timestep(cfg, sim, cm, start.r_min);
    if (!warn.empty() && root) std::cerr << "sid: " << warn << "\n";
    // About 100 thermo rows: over [run] steps, or over the time the impact's driver takes to cross the bed.
    const double planned = cfg.steps > 0 || !cfg.impact
                               ? static_cast<double>(cfg.steps)
                               : cfg.sim.domain.length(0) / cfg.impact->v0 / cfg.sim.dt;
    if (cfg.thermo_every == 0)
      cfg.thermo_every = std::max<std::uint64_t>(1, static_cast<std::uint64_t>(planned / 100));
    // A resumed run continues exactly where it stopped; a new run (also one starting from a checkpointed bed,
    // whose contact histories carry over) begins with the LIGGGHTS setup pass: lists, ghosts, t = 0 forces.
    if (!resuming) {
      sim.mark_dirty();
      sim.setup();
      check_start_overlaps(cfg, sim, cm);
    }
    // Past every check of the setup: only now is an earlier run replaced and the directory made.
    if (root && !resuming) {
      clear_earlier_run(out);
      std::ofstream(out / "config.toml") << config_echo(cfg);
    }
    MPI_Barrier(comm);
    RunOutputs outputs(out, cfg, sim, *exchange, comm, resuming);
    Runner runner(sim, cm, RunnerOptions{quiet, cfg.progress_seconds});
    const std::unique_ptr<Stage> stage = run_stage(cfg, sim, cm, comm);
    runner.add_stage(*stage);
    outputs.schedule(runner);
    std::unique_ptr<PostDumps> post;  // the decks' dump pair ([post])
    if (cfg.post) {
      auto* impact = dynamic_cast<ImpactStage*>(stage.get());
      post = std::make_unique<PostDumps>(out, post_dump_every(*cfg.post, impact), cfg.post->axes, cm);
      post->schedule(sim, runner, impact);
    }
    if (resuming && cfg.impact) {  // inside the experiment where it stopped (a timed run needs only the step)
      const auto x = nlohmann::json::parse(start.meta.extra_json, nullptr, false);
      try {
        runner.restore(x.at("runner"));
      } catch (const std::exception& e) {
        throw ConfigError(start.checkpoint + ": no impact state to resume from (" + e.what() + ")");
      }
      if (runner.finished()) throw ConfigError("the impact run in " + out.string() + " has already ended");
    }
    const std::int64_t n0 = cm.sum_all(static_cast<std::int64_t>(sim.store().n_owned()));
    if (!quiet)
      std::cout << "sid: " << n0 << " particles, " << cfg.steps << " steps of " << cfg.sim.dt << " s -> "
                << out.string() << (cm.size() > 1 ? " on " + std::to_string(cm.size()) + " ranks" : "")
                << "\n"
                << (resuming ? "sid: resumed from " + start.checkpoint + " at step " +
                                   std::to_string(sim.counters().step) + "\n"
                             : "");
    if (runner.run() == Runner::Outcome::kStopped) {
      outputs.close();
      const std::string path = outputs.write_checkpoint(runner);
      if (root)
        std::cerr << "sid: stop signal received: checkpoint at step " << sim.counters().step << " written to "
                  << path << "; continue with: sid run --resume " << out.string() << "\n";
      return kExitCheckpointed;
    }
    stop_signals.release();
    const std::string final_checkpoint = outputs.finish(runner);
    nlohmann::json results = nlohmann::json::object();
    if (const auto* impact = dynamic_cast<const ImpactStage*>(stage.get())) {
      results = impact_summary(*impact);
      const std::int64_t lost = cm.sum_all(static_cast<std::int64_t>(sim.counters().lost));
      if (root) results["assessment"] = assess_impact(cfg, results, lost);
      if (impact->sensors() && root)
        write_sensors_file((out / "sensors.h5").string(), impact->sensors()->record(), cfg.impact->v0);
    }
    if (!changes.empty()) results["config_changes_on_resume"] = changes;
    write_run_summary(out, cfg, config_path, sim, *exchange, runner, n0, start.checkpoint, final_checkpoint,
                      results);
    if (!quiet) {
      for (const std::string& line : exchange->balance_log()) std::printf("sid: %s\n", line.c_str());
      if (results.contains("end_reason"))
        std::printf("sid: impact ended: %s\n", results["end_reason"].get<std::string>().c_str());
      const double wall = runner.process_wall_seconds();
      std::printf("sid: done in %.2f s (%.3g M particle-steps/s); results in %s\n", wall,
                  wall > 0 ? runner.particle_steps() / wall / 1e6 : 0.0, out.string().c_str());
    }
    return 0;
  });
}

}  // namespace sid
