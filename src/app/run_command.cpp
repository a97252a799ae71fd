#include "app/run_command.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "app/diagnostics.h"
#include "app/generators.h"
#include "app/simulation.h"
#include "io/config.h"
#include "io/liggghts_data.h"
#include "io/liggghts_dump.h"
#include "io/summary.h"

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

std::string hms(double s) {
  if (!std::isfinite(s) || s < 0) return "--:--:--";
  const long t = static_cast<long>(s + 0.5);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", t / 3600, (t / 60) % 60, t % 60);
  return buf;
}

}  // namespace

int run_command(const RunOptions& opt) {
  namespace fs = std::filesystem;
  RunConfig cfg;
  try {
    cfg = load_config(opt.config);
  } catch (const ConfigError& e) {
    std::cerr << "sid: error: " << e.what() << "\n";
    return 2;
  }
  const fs::path out =
      opt.output_dir.empty() ? fs::path(fs::path(opt.config).stem().string()) : fs::path(opt.output_dir);
  try {
    fs::create_directories(out);
    // Particles: data file or generator.
    DataFile data;
    if (!cfg.initial.empty()) {
      try {
        data = read_liggghts_data(cfg.initial);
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
    if (!cfg.initial.empty()) {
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
    if (!cfg.initial.empty()) {
      sim.store().reserve(data.atoms.size());
      for (const auto& a : data.atoms)
        sim.add_particle(a.id, a.type - 1, 0.5 * a.diameter, a.density, a.x, a.v, a.w);
    } else {
      const std::int64_t placed = generate_particles(sim, *cfg.generate);
      if (placed < cfg.generate->count)
        throw ConfigError(cfg.path + ": [generate] count: could place only " + std::to_string(placed) +
                          " of " + std::to_string(cfg.generate->count) +
                          " non-overlapping particles in the region");
    }
    ParticleStore& s = sim.store();
    for (const SetOp& op : cfg.sets)
      for (std::size_t i = 0; i < s.n_owned(); ++i) {
        if (!selected(op, s.id[i], s.x[i])) continue;
        if (op.velocity) s.v[i] = *op.velocity;
        if (op.omega) s.w[i] = *op.omega;
        if (op.frozen) s.flags[i] = *op.frozen ? (s.flags[i] | kFrozen) : (s.flags[i] & ~kFrozen);
      }
    // Time-step check at the impact speed.
    double speed = cfg.impact_speed;
    if (speed <= 0) {
      speed = std::max(max_speed(s), std::sqrt(2.0 * cfg.sim.gravity.norm() * cfg.sim.domain.length(2)));
      if (speed <= 0) speed = 1.0;
      cfg.impact_speed = speed;
    }
    const std::string warn = check_timestep(cfg, mt, r_min, speed);
    if (!warn.empty()) std::cerr << "sid: " << warn << "\n";
    if (cfg.thermo_every == 0) cfg.thermo_every = std::max<std::uint64_t>(1, cfg.steps / 100);
    {
      std::ofstream echo(out / "config.toml");
      echo << config_echo(cfg);
    }

    sim.setup();
    std::ofstream thermo(out / "thermo.csv");
    thermo.precision(10);
    thermo << "step,time_s,kinetic_J,rotational_J,elastic_J,contacts,max_overlap_over_R,rebuilds\n";
    auto write_thermo = [&] {
      const EnergyReport e = energy_report(sim);
      const auto& c = sim.counters();
      thermo << c.step << "," << c.time << "," << e.kinetic_translational << "," << e.kinetic_rotational
             << "," << e.elastic << "," << c.last.contacts << "," << e.max_overlap_ratio << "," << c.rebuilds
             << "\n";
    };
    write_thermo();
    std::FILE* traj = nullptr;
    if (cfg.dump_every > 0) {
      traj = std::fopen((out / "trajectory.dump").c_str(), "w");
      if (!traj) throw std::runtime_error((out / "trajectory.dump").string() + ": cannot write");
      append_dump(traj, dump_frame(sim));
    }
    const std::size_t n0 = s.n_owned();
    if (!opt.quiet)
      std::cout << "sid: " << n0 << " particles, " << cfg.steps << " steps of " << cfg.sim.dt << " s -> "
                << out.string() << "\n";
    using clock = std::chrono::steady_clock;
    const auto t0 = clock::now();
    auto last = t0;
    double particle_steps = 0;
    for (std::uint64_t k = 0; k < cfg.steps; ++k) {
      sim.step();
      particle_steps += static_cast<double>(s.n_owned());
      if (sim.counters().step % cfg.thermo_every == 0) write_thermo();
      if (traj && sim.counters().step % cfg.dump_every == 0) append_dump(traj, dump_frame(sim));
      const auto now = clock::now();
      if (!opt.quiet && std::chrono::duration<double>(now - last).count() >= cfg.progress_seconds) {
        last = now;
        const double el = std::chrono::duration<double>(now - t0).count();
        const double frac = static_cast<double>(k + 1) / cfg.steps;
        std::printf("step %llu/%llu (%.1f %%)  t = %.6g s  %.3g M particle-steps/s  ETA %s\n",
                    static_cast<unsigned long long>(k + 1), static_cast<unsigned long long>(cfg.steps),
                    100 * frac, sim.counters().time, particle_steps / el / 1e6, hms(el / frac - el).c_str());
        std::fflush(stdout);
      }
    }
    const double wall = std::chrono::duration<double>(clock::now() - t0).count();
    if (traj && std::fclose(traj) != 0) throw std::runtime_error("trajectory.dump: write failed");
    write_dump((out / cfg.final_dump).string(), dump_frame(sim));
    const EnergyReport e = energy_report(sim);
    const auto& c = sim.counters();
    nlohmann::json j = {
        {"sid_version", "0.1.0"},
        {"config", fs::absolute(opt.config).string()},
        {"particles_initial", n0},
        {"particles_final", s.n_owned()},
        {"steps", c.step},
        {"timestep_s", cfg.sim.dt},
        {"simulated_time_s", c.time},
        {"wall_time_s", wall},
        {"particle_steps_per_second", wall > 0 ? particle_steps / wall : 0.0},
        {"neighbor_rebuilds", c.rebuilds},
        {"lost_particles", c.lost},
        {"movers_removed", c.movers_removed},
        {"kinetic_energy_J", e.kinetic_translational},
        {"rotational_energy_J", e.kinetic_rotational},
        {"elastic_energy_J", e.elastic},
        {"contacts", c.last.contacts},
        {"max_overlap_over_radius", e.max_overlap_ratio},
        {"impact_speed_for_dt_check_m_per_s", cfg.impact_speed},
        {"final_dump", cfg.final_dump},
    };
    write_json_atomic((out / "summary.json").string(), j);
    if (!opt.quiet)
      std::printf("sid: done in %.2f s (%.3g M particle-steps/s); results in %s\n", wall,
                  wall > 0 ? particle_steps / wall / 1e6 : 0.0, out.string().c_str());
    return 0;
  } catch (const ConfigError& e) {
    std::cerr << "sid: error: " << e.what() << "\n";
    return 2;
  } catch (const LostParticleError& e) {
    std::cerr << "sid: error: " << e.what() << "\n";
    return 3;
  } catch (const std::exception& e) {
    std::cerr << "sid: error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace sid
