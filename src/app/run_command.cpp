#include "app/run_command.h"

#include <mpi.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "app/exchange_setup.h"
#include "app/format_duration.h"
#include "app/stop_signal.h"
#include "engine/generators.h"
#include "engine/simulation.h"
#include "io/checkpoint.h"
#include "io/config.h"
#include "io/h5md_snapshot.h"
#include "io/liggghts_data.h"
#include "io/liggghts_dump.h"
#include "io/liggghts_export.h"
#include "io/parallel_output.h"
#include "io/summary.h"
#include "sensors/diagnostics.h"

namespace sid {

namespace {

bool selected(const SetOp& op, std::int64_t id, const Vec3& x) {
  if (op.ids && std::find(op.ids->begin(), op.ids->end(), id) == op.ids->end()) return false;
  if (op.region) {
    const auto& b = *op.region;
    for (int a = 0; a < 3; ++a)
      if (x[a] < b[2 * a] || x[a] > b[2 * a + 1]) return false;
  }
  return true;
}

}  // namespace

int run_command(const RunOptions& opt) {
  namespace fs = std::filesystem;
  MPI_Comm comm = MPI_COMM_WORLD;
  int rank = 0, ranks = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &ranks);
  const bool root = rank == 0;
  const bool quiet = opt.quiet || !root;
  const bool resuming = !opt.resume.empty();
  const std::string config_path = resuming ? (fs::path(opt.resume) / "config.toml").string() : opt.config;
  RunConfig cfg;
  try {
    if (resuming && !fs::exists(config_path))
      throw ConfigError(opt.resume + ": not a sid run directory (no config.toml)");
    cfg = load_config(config_path);
    if (opt.steps >= 0) cfg.steps = static_cast<std::uint64_t>(opt.steps);
  } catch (const ConfigError& e) {
    if (root) std::cerr << "sid: error: " << e.what() << "\n";
    return 2;  // every rank parses the same file and fails the same way
  }
  const fs::path out = resuming                 ? fs::path(opt.resume)
                       : opt.output_dir.empty() ? fs::path(fs::path(opt.config).stem().string())
                                                : fs::path(opt.output_dir);
  // From here on a SIGTERM / SIGUSR1 is turned into a checkpoint at the next step boundary.
  catch_stop_signals(true);
  try {
    // A checkpoint to start from: the newest readable one of a resumed run (damaged ones are reported and
    // skipped, so the previous checkpoint is used), or [run] initial = "*.h5".
    std::string restart_file = cfg.checkpoint_initial;
    RestartState restart;
    CheckpointMeta restart_meta;
    if (resuming) {
      restart_file.clear();
      for (const std::string& c : list_checkpoints(out.string())) {
        try {
          restart = read_checkpoint(c, comm, &restart_meta);
          restart_file = c;
          break;
        } catch (const CheckpointError& e) {
          if (root) std::cerr << "sid: warning: skipping checkpoint " << e.what() << "\n";
        }
      }
      if (restart_file.empty())
        throw ConfigError(out.string() + ": no valid checkpoint in " + (out / "checkpoints").string());
    } else if (!restart_file.empty()) {
      try {
        restart = read_checkpoint(restart_file, comm, &restart_meta);
      } catch (const CheckpointError& e) {
        throw ConfigError(e.what());
      }
    }
    if (!restart_file.empty()) {
      for (int a = 0; a < 3; ++a)  // the bed's box unless [domain] gives the size
        if (!cfg.box_given[a]) {
          cfg.sim.domain.lo[a] = restart.box_lo[a];
          cfg.sim.domain.hi[a] = restart.box_hi[a];
        }
      if (!resuming) {  // a prepared bed starts a new run: its histories stay, its clock restarts
        restart.step = 0;
        restart.time = 0;
      }
    }
    if (root) fs::create_directories(out);
    // Particles: data file or generator.
    DataFile data;
    if (!cfg.initial.empty() && restart_file.empty()) {
      try {
        if (is_liggghts_dump(cfg.initial)) {  // a user's existing bed as a LIGGGHTS dump
          std::vector<double> rho;
          for (const Species& sp : cfg.species) rho.push_back(sp.density);
          data = read_liggghts_dump_as_bed(cfg.initial, rho);
        } else {
          data = read_liggghts_data(cfg.initial);
        }
      } catch (const std::runtime_error& e) {
        throw ConfigError(e.what());  // bad input: exit code 2 like a bad config
      }
      if (data.atom_types > static_cast<int>(cfg.species.size()))
        throw ConfigError(cfg.path + ": the data file has " + std::to_string(data.atom_types) +
                          " atom types but only " + std::to_string(cfg.species.size()) +
                          " [[species]] are defined (type k is the k-th [[species]])");
      Domain& d = cfg.sim.domain;
      for (int a = 0; a < 3; ++a)
        if (!cfg.box_given[a]) {
          d.lo[a] = data.lo[a];
          d.hi[a] = data.hi[a];
        }
    }
    double r_max = 0, r_min = 1e300;
    if (!restart_file.empty()) {
      for (double r : restart.radius) r_max = std::max(r_max, r), r_min = std::min(r_min, r);
    } else if (!cfg.initial.empty()) {
      for (const auto& a : data.atoms) {
        r_max = std::max(r_max, 0.5 * a.diameter);
        r_min = std::min(r_min, 0.5 * a.diameter);
      }
    } else {
      r_max = r_min = cfg.species[cfg.generate->species].radius;
    }
    if (!cfg.skin_given) cfg.sim.skin = 0.5 * r_max;
    MaterialTable mt(cfg.species, cfg.interaction);
    Simulation sim(cfg.sim, mt);
    // Slabs along x, one per rank; faces snap to columns one pair cutoff + skin wide.
    const std::unique_ptr<DomainExchange> exchange = make_exchange(comm, cfg, cfg.sim.domain, r_max);
    sim.set_exchange(exchange.get());
    Communicator& cm = exchange->comm();
    if (!restart_file.empty()) {
      try {
        sim.restore(restart);
      } catch (const std::invalid_argument& e) {
        throw ConfigError(restart_file + ": " + e.what());
      }
      if (resuming && cfg.steps <= sim.counters().step)
        throw ConfigError("the run in " + out.string() + " is already at step " +
                          std::to_string(sim.counters().step) + " (its checkpoint); --steps " +
                          std::to_string(cfg.steps) + " would do nothing: give the new total, larger than " +
                          std::to_string(sim.counters().step));
    } else if (!cfg.initial.empty()) {
      sim.store().reserve(data.atoms.size());
      for (const auto& a : data.atoms)
        if (exchange->owns(a.x))  // every rank reads the file and keeps its own slab
          sim.add_particle(a.id, a.type - 1, 0.5 * a.diameter, a.density, a.x, a.v, a.w);
    } else {
      const std::int64_t placed = generate_particles(sim, *cfg.generate);
      if (placed < cfg.generate->count)
        throw ConfigError(cfg.path + ": [generate] count: could place only " + std::to_string(placed) +
                          " of " + std::to_string(cfg.generate->count) +
                          " non-overlapping particles in the region");
    }
    ParticleStore& s = sim.store();
    if (restart_file.empty()) {  // generators run identically on every rank; keep this slab's part
      std::vector<std::size_t> foreign;
      for (std::size_t i = 0; i < s.n_owned(); ++i)
        if (!exchange->owns(s.x[i])) foreign.push_back(i);
      s.remove_owned(foreign);
    }
    // [[set]] acts on a fresh start (a resumed run already carries its effect).
    int set_number = 0;
    for (const SetOp& op : resuming ? std::vector<SetOp>{} : cfg.sets) {
      ++set_number;
      std::int64_t hits = 0;
      for (std::size_t i = 0; i < s.n_owned(); ++i) {
        if (!selected(op, s.id[i], s.x[i])) continue;
        ++hits;
        if (op.velocity) s.v[i] = *op.velocity;
        if (op.omega) s.w[i] = *op.omega;
        if (op.frozen) s.flags[i] = *op.frozen ? (s.flags[i] | kFrozen) : (s.flags[i] & ~kFrozen);
      }
      // A selection that matches nothing is almost always a unit or region mistake: say so.
      if (cm.sum_all(hits) == 0 && root)
        std::cerr << "sid: warning: " << cfg.path << ": [[set]] number " << set_number
                  << " selects no particle (check its ids or region, in metres)\n";
    }
    if (!opt.export_liggghts.empty()) {
      if (ranks > 1) throw ConfigError("sid export-liggghts runs on one rank");
      export_liggghts(opt.export_liggghts, cfg, sim);
      if (!quiet)
        std::printf("sid: wrote %s/bed.data and %s/in.sid (run: cd %s && liggghts -in in.sid)\n",
                    opt.export_liggghts.c_str(), opt.export_liggghts.c_str(), opt.export_liggghts.c_str());
      return 0;
    }
    // Time-step check at the impact speed.
    double speed = cfg.impact_speed;
    if (speed <= 0) {
      const double vmax = cm.max_all(max_speed(s));
      speed = std::max(vmax, std::sqrt(2.0 * cfg.sim.gravity.norm() * cfg.sim.domain.length(2)));
      if (speed <= 0) speed = 1.0;
      cfg.impact_speed = speed;
    }
    const std::string warn = check_timestep(cfg, mt, r_min, speed);
    if (!warn.empty() && root) std::cerr << "sid: " << warn << "\n";
    if (cfg.thermo_every == 0) cfg.thermo_every = std::max<std::uint64_t>(1, cfg.steps / 100);
    if (root && !resuming) {
      std::ofstream echo(out / "config.toml");
      echo << config_echo(cfg);
    }
    // Global views of per-rank results.
    auto global_energy = [&] {
      const EnergyReport e = energy_report(sim);
      return reduce_energy(e, cm);
    };
    auto global_count = [&](std::int64_t v) { return cm.sum_all(v); };
    const std::string config_text = config_echo(cfg);
    auto snapshot = [&] {
      if (root) fs::create_directories(out / "snapshots");
      MPI_Barrier(comm);
      char name[64];
      std::snprintf(name, sizeof name, "step_%09llu.h5",
                    static_cast<unsigned long long>(sim.counters().step));
      write_h5md_snapshot((out / "snapshots" / name).string(), sim, comm, config_text);
    };
    auto global_frame = [&] { return gather_frame(dump_frame(sim), cm); };

    // Checkpoints: checkpoints/step_<N>.h5, the newest checkpoint_keep kept.
    auto checkpoint = [&] {
      if (root) fs::create_directories(out / "checkpoints");
      char name[64];
      std::snprintf(name, sizeof name, "step_%012llu.h5",
                    static_cast<unsigned long long>(sim.counters().step));
      const fs::path path = out / "checkpoints" / name;
      CheckpointMeta meta;
      meta.config_text = config_text;
      meta.extra_json = "{\"command\": \"run\"}";
      MPI_Barrier(comm);
      write_checkpoint(path.string(), sim.capture(), meta, comm);
      if (root) {
        const auto all = list_checkpoints(out.string());
        for (std::size_t k = static_cast<std::size_t>(cfg.checkpoint_keep); k < all.size(); ++k)
          fs::remove(all[k]);
      }
      return path.string();
    };
    // A resumed run continues exactly where it stopped; a new run (also one starting from a checkpointed bed,
    // whose contact histories carry over) begins with the LIGGGHTS setup pass: lists, ghosts, t = 0 forces.
    if (!resuming) {
      sim.mark_dirty();
      sim.setup();
    }
    std::ofstream thermo;
    if (root) {
      thermo.open(out / "thermo.csv", resuming ? std::ios::app : std::ios::trunc);
      thermo.precision(10);
      if (!resuming)
        thermo << "step,time_s,kinetic_J,rotational_J,elastic_J,contacts,max_overlap_over_R,rebuilds,"
                  "stale_springs\n";
    }
    auto write_thermo = [&] {
      const EnergyReport e = global_energy();
      const auto& c = sim.counters();
      const std::int64_t contacts = global_count(static_cast<std::int64_t>(c.last.contacts));
      const std::int64_t stale = global_count(static_cast<std::int64_t>(c.stale_springs));
      if (!root) return;
      thermo << c.step << "," << c.time << "," << e.kinetic_translational << "," << e.kinetic_rotational
             << "," << e.elastic << "," << contacts << "," << e.max_overlap_ratio << "," << c.rebuilds << ","
             << stale << "\n";
    };
    if (!resuming) write_thermo();
    std::FILE* traj = nullptr;
    if (cfg.dump_every > 0) {
      const DumpFrame fr = resuming ? DumpFrame{} : global_frame();
      if (root) {
        traj = std::fopen((out / "trajectory.dump").c_str(), resuming ? "a" : "w");
        if (!traj) throw std::runtime_error((out / "trajectory.dump").string() + ": cannot write");
        if (!resuming) append_dump(traj, fr);
      }
    }
    const std::int64_t n0 = global_count(static_cast<std::int64_t>(s.n_owned()));
    if (!quiet)
      std::cout << "sid: " << n0 << " particles, " << cfg.steps << " steps of " << cfg.sim.dt << " s -> "
                << out.string() << (ranks > 1 ? " on " + std::to_string(ranks) + " ranks" : std::string())
                << "\n";
    if (!quiet && resuming)
      std::cout << "sid: resumed from " << restart_file << " at step " << sim.counters().step << "\n";
    using clock = std::chrono::steady_clock;
    const auto t0 = clock::now();
    auto last = t0;
    double particle_steps = 0;
    const std::uint64_t first = sim.counters().step;
    for (std::uint64_t k = first; k < cfg.steps; ++k) {
      sim.step();
      particle_steps += static_cast<double>(n0);
      if (sim.counters().step % cfg.thermo_every == 0) write_thermo();
      if (cfg.snapshot_every > 0 && sim.counters().step % cfg.snapshot_every == 0) snapshot();
      if (cfg.dump_every > 0 && sim.counters().step % cfg.dump_every == 0) {
        const DumpFrame fr = global_frame();
        if (traj) append_dump(traj, fr);
      }
      if (cfg.checkpoint_every > 0 && sim.counters().step % cfg.checkpoint_every == 0 &&
          sim.counters().step < cfg.steps)
        checkpoint();
      // Every rank stops at the same step boundary, whichever of them got the signal.
      if (stop_requested(cm, sim.counters().step)) {
        if (traj) std::fclose(traj);
        thermo.flush();
        const std::string path = checkpoint();
        if (root)
          std::cerr << "sid: stop signal received: checkpoint at step " << sim.counters().step
                    << " written to " << path << "; continue with: sid run --resume " << out.string() << "\n";
        catch_stop_signals(false);
        return kExitCheckpointed;
      }
      const auto now = clock::now();
      if (!quiet && std::chrono::duration<double>(now - last).count() >= cfg.progress_seconds) {
        last = now;
        const double el = std::chrono::duration<double>(now - t0).count();
        const double frac = static_cast<double>(k + 1 - first) / static_cast<double>(cfg.steps - first);
        std::printf("step %llu/%llu (%.1f %%)  t = %.6g s  %.3g M particle-steps/s  ETA %s  [%s]\n",
                    static_cast<unsigned long long>(k + 1), static_cast<unsigned long long>(cfg.steps),
                    100.0 * (k + 1) / cfg.steps, sim.counters().time, particle_steps / el / 1e6,
                    hms(el / frac - el).c_str(), sim.timers().top(3).c_str());
        std::fflush(stdout);
      }
    }
    catch_stop_signals(false);
    const double wall = std::chrono::duration<double>(clock::now() - t0).count();
    if (traj && std::fclose(traj) != 0) throw std::runtime_error("trajectory.dump: write failed");
    const std::string final_checkpoint = checkpoint();  // the end state, to extend the run or reuse the bed
    if (cfg.snapshot_every > 0 && sim.counters().step % cfg.snapshot_every != 0) snapshot();
    const DumpFrame final_frame = global_frame();
    if (root) write_dump((out / cfg.final_dump).string(), final_frame);
    const EnergyReport e = global_energy();
    const auto& c = sim.counters();
    const std::int64_t n_final = global_count(static_cast<std::int64_t>(s.n_owned()));
    const std::int64_t lost = global_count(static_cast<std::int64_t>(c.lost));
    const std::int64_t movers_removed = global_count(static_cast<std::int64_t>(c.movers_removed));
    const std::int64_t contacts = global_count(static_cast<std::int64_t>(c.last.contacts));
    const std::int64_t halo = global_count(static_cast<std::int64_t>(exchange->halo_ghosts()));
    const double halo_max = cm.max_all(static_cast<double>(exchange->halo_ghosts()));
    const std::vector<double> faces = exchange->slab_faces();  // rank r owns [faces[r], faces[r + 1])
    // Wall-clock seconds per step phase, the slowest rank's (rank 0's own in the progress line).
    nlohmann::json phases = nlohmann::json::object();
    for (int ph = 0; ph < static_cast<int>(Phase::kCount); ++ph) {
      const double sec = sim.timers().seconds[ph];
      phases[phase_name(static_cast<Phase>(ph))] = cm.max_all(sec);
    }
    nlohmann::json j = {
        {"sid_version", "0.1.0"},
        {"config", fs::absolute(config_path).string()},
        {"particles_initial", n0},
        {"particles_final", n_final},
        {"ranks", ranks},
        {"rebalances", exchange->balance_log().size()},
        {"slab_imbalance", exchange->imbalance()},
        {"slab_faces_x_m", faces},
        {"halo_ghosts_total", halo},
        {"halo_ghosts_max_per_rank", halo_max},
        {"halo_bytes_per_step_max_per_rank", 72.0 * halo_max},
        {"steps", c.step},
        {"timestep_s", cfg.sim.dt},
        {"simulated_time_s", c.time},
        {"wall_time_s", wall},
        {"particle_steps_per_second", wall > 0 ? particle_steps / wall : 0.0},
        {"phase_seconds", phases},
        {"neighbor_rebuilds", c.rebuilds},
        {"lost_particles", lost},
        {"movers_removed", movers_removed},
        {"stale_springs", global_count(static_cast<std::int64_t>(c.stale_springs))},
        {"kinetic_energy_J", e.kinetic_translational},
        {"rotational_energy_J", e.kinetic_rotational},
        {"elastic_energy_J", e.elastic},
        {"contacts", contacts},
        {"max_overlap_over_radius", e.max_overlap_ratio},
        {"impact_speed_for_dt_check_m_per_s", cfg.impact_speed},
        {"final_dump", cfg.final_dump},
        {"final_checkpoint", fs::relative(final_checkpoint, out).string()},
        {"resumed_from", restart_file},
    };
    if (root) write_json_atomic((out / "summary.json").string(), j);
    if (!quiet)
      for (const std::string& line : exchange->balance_log()) std::printf("sid: %s\n", line.c_str());
    if (!quiet)
      std::printf("sid: done in %.2f s (%.3g M particle-steps/s); results in %s\n", wall,
                  wall > 0 ? particle_steps / wall / 1e6 : 0.0, out.string().c_str());
    return 0;
  } catch (const ConfigError& e) {
    if (root) std::cerr << "sid: error: " << e.what() << "\n";  // raised alike on every rank
    return 2;
  } catch (const LostParticleError& e) {
    // Raised on every rank together; the rank that lost the particle knows which one.
    if (std::string(e.what()).rfind("particle ", 0) == 0) std::cerr << "sid: error: " << e.what() << "\n";
    return 3;
  } catch (const std::exception& e) {
    std::cerr << "sid: error (rank " << rank << "): " << e.what() << "\n";
    if (ranks > 1) MPI_Abort(comm, 1);  // the other ranks may be waiting in a collective
    return 1;
  }
}

}  // namespace sid
