#include "app/run_outputs.h"

#include <iostream>
#include <stdexcept>

#include "app/simulation_checkpoint.h"
#include "core/field_packing.h"
#include "io/append_files.h"
#include "io/checkpoint.h"
#include "io/h5md_snapshot.h"
#include "io/liggghts_dump.h"
#include "io/parallel_output.h"
#include "io/summary.h"
#include "sensors/diagnostics.h"

namespace sid {

namespace fs = std::filesystem;

RunOutputs::RunOutputs(fs::path dir, const RunConfig& cfg, Simulation& sim, DomainExchange& ex, MPI_Comm comm,
                       bool resuming)
    : dir_(std::move(dir)),
      cfg_(cfg),
      sim_(sim),
      ex_(ex),
      comm_(comm),
      root_(ex.comm().rank() == 0),
      config_text_(config_echo(cfg)) {
  static const char* const header =
      "step,time_s,kinetic_J,rotational_J,elastic_J,contacts,max_overlap_over_R,rebuilds,stale_springs\n";
  if (root_) {
    // A resumed run's appended files end at its checkpoint's step (rows written after it, or cut short by a
    // kill, go): the run appends what follows exactly once.
    const std::uint64_t step = sim.counters().step;
    if (resuming) {
      const std::uint64_t rows = cut_csv_after_step((dir_ / "thermo.csv").string(), step, header);
      const std::uint64_t frames =
          cfg.dump_every > 0 ? cut_dump_after_step((dir_ / "trajectory.dump").string(), step) : 0;
      if (rows + frames > 0)
        std::cerr << "sid: resuming at step " << step << ": cut " << rows << " thermo.csv row(s) and "
                  << frames << " trajectory.dump frame(s) written after the checkpoint\n";
    }
    thermo_.open(dir_ / "thermo.csv", resuming ? std::ios::app : std::ios::trunc);
    thermo_.precision(10);
    if (!resuming) thermo_ << header;
  }
  if (!resuming) write_thermo();
  if (cfg.dump_every > 0) {
    if (root_) traj_ = std::fopen((dir_ / "trajectory.dump").c_str(), resuming ? "a" : "w");
    if (!resuming) append_gathered_dump(traj_, sim_, ex_.comm());  // rank 0 writes (if it could open it)
    if (root_ && !traj_) throw std::runtime_error((dir_ / "trajectory.dump").string() + ": cannot write");
  }
}

RunOutputs::~RunOutputs() {
  if (traj_) std::fclose(traj_);
}

void RunOutputs::schedule(Runner& runner) {
  runner.every(cfg_.thermo_every, [this](Simulation&) { write_thermo(); });
  runner.every(cfg_.snapshot_every, [this](Simulation&) { write_snapshot(); });
  runner.every(cfg_.dump_every, [this](Simulation&) { write_frame(); });
  runner.every(cfg_.checkpoint_every, [this, &runner](Simulation& sim) {
    // The end state gets its own (an impact run's end is not known in advance).
    if (cfg_.steps == 0 || sim.counters().step < cfg_.steps) write_checkpoint(runner);
  });
}

void RunOutputs::write_thermo() {
  Communicator& cm = ex_.comm();
  const EnergyReport e = reduce_energy(energy_report(sim_), cm);
  const auto& c = sim_.counters();
  const std::int64_t contacts = cm.sum_all(static_cast<std::int64_t>(c.last.contacts));
  const std::int64_t stale = cm.sum_all(static_cast<std::int64_t>(c.stale_springs));
  if (!root_) return;
  thermo_ << c.step << "," << c.time << "," << e.kinetic_translational << "," << e.kinetic_rotational << ","
          << e.elastic << "," << contacts << "," << e.max_overlap_ratio << "," << c.rebuilds << "," << stale
          << "\n";
}

void RunOutputs::write_snapshot() {
  if (root_) fs::create_directories(dir_ / "snapshots");
  MPI_Barrier(comm_);
  char name[64];
  std::snprintf(name, sizeof name, "step_%09llu.h5", static_cast<unsigned long long>(sim_.counters().step));
  write_h5md_snapshot((dir_ / "snapshots" / name).string(), sim_, comm_, config_text_);
}

void RunOutputs::write_frame() {
  append_gathered_dump(traj_, sim_, ex_.comm());
}

std::string RunOutputs::write_checkpoint(const Runner& runner) {
  if (root_) fs::create_directories(dir_ / "checkpoints");
  char name[64];
  std::snprintf(name, sizeof name, "step_%012llu.h5", static_cast<unsigned long long>(sim_.counters().step));
  const fs::path path = dir_ / "checkpoints" / name;
  // What the appended files hold up to this step is on disk before the checkpoint that vouches for it.
  flush_appended();
  CheckpointMeta meta;
  meta.config_text = config_text_;
  meta.extra_json = nlohmann::json{{"command", "run"}, {"runner", runner.state()}}.dump();
  MPI_Barrier(comm_);
  write_simulation_checkpoint(path.string(), sim_, meta, comm_);
  if (root_) {
    const auto all = list_checkpoints(dir_.string());
    for (std::size_t k = static_cast<std::size_t>(cfg_.checkpoint_keep); k < all.size(); ++k)
      fs::remove(all[k]);
  }
  return path.string();
}

void RunOutputs::flush_appended() {
  if (!root_) return;
  thermo_.flush();
  if (traj_ && std::fflush(traj_) != 0) throw std::runtime_error("trajectory.dump: write failed");
  if (!thermo_) throw std::runtime_error("thermo.csv: write failed");
}

void RunOutputs::close() {
  thermo_.flush();
  if (traj_) {
    const int rc = std::fclose(traj_);
    traj_ = nullptr;
    if (rc != 0) throw std::runtime_error("trajectory.dump: write failed");
  }
}

std::string RunOutputs::finish(const Runner& runner) {
  close();
  const std::string final_checkpoint = write_checkpoint(runner);  // to extend the run or reuse the bed
  if (cfg_.snapshot_every > 0 && sim_.counters().step % cfg_.snapshot_every != 0) write_snapshot();
  write_gathered_dump((dir_ / cfg_.final_dump).string(), sim_, ex_.comm());
  return final_checkpoint;
}

void write_run_summary(const fs::path& dir, const RunConfig& cfg, const std::string& config_path,
                       const Simulation& sim, DomainExchange& ex, const Runner& runner, std::int64_t n0,
                       const std::string& resumed_from, const std::string& final_checkpoint,
                       const nlohmann::json& results) {
  Communicator& cm = ex.comm();
  auto global = [&](std::uint64_t v) { return cm.sum_all(static_cast<std::int64_t>(v)); };
  const EnergyReport e = reduce_energy(energy_report(sim), cm);
  const auto& c = sim.counters();
  const std::int64_t n_final = global(sim.store().n_owned());
  const std::int64_t halo = global(ex.halo_ghosts());
  const double halo_max = cm.max_all(static_cast<double>(ex.halo_ghosts()));
  // Wall-clock seconds per step phase, the slowest rank's (rank 0's own in the progress line).
  nlohmann::json phases = nlohmann::json::object();
  for (int ph = 0; ph < static_cast<int>(Phase::kCount); ++ph)
    phases[phase_name(static_cast<Phase>(ph))] = cm.max_all(sim.timers().seconds[ph]);
  const double wall = runner.process_wall_seconds();
  const double cpu = cm.max_all(runner.process_cpu_seconds());
  nlohmann::json j = {
      {"sid_version", "0.1.0"},
      {"config", fs::absolute(config_path).string()},
      {"particles_initial", n0},
      {"particles_final", n_final},
      {"ranks", cm.size()},
      {"rebalances", ex.balance_log().size()},
      {"slab_imbalance", ex.imbalance()},
      {"slab_faces_x_m", ex.slab_faces()},  // rank r owns [faces[r], faces[r + 1])
      {"halo_ghosts_total", halo},
      {"halo_ghosts_max_per_rank", halo_max},
      {"halo_bytes_per_step_max_per_rank", static_cast<double>(kForwardBytesPerGhost) * halo_max},
      {"steps", c.step},
      {"timestep_s", cfg.sim.dt},
      {"simulated_time_s", c.time},
      {"wall_time_s", wall},
      {"particle_steps_per_second", wall > 0 ? runner.particle_steps() / wall : 0.0},
      {"cpu_time_s", cpu},  // the slowest rank's CPU seconds in the step loop
      {"particle_steps_per_cpu_second", cpu > 0 ? runner.particle_steps() / cpu : 0.0},
      {"phase_seconds", phases},
      {"neighbor_rebuilds", c.rebuilds},
      {"lost_particles", global(c.lost)},
      {"movers_removed", global(c.movers_removed)},
      {"stale_springs", global(c.stale_springs)},
      {"kinetic_energy_J", e.kinetic_translational},
      {"rotational_energy_J", e.kinetic_rotational},
      {"elastic_energy_J", e.elastic},
      {"contacts", global(c.last.contacts)},
      {"max_overlap_over_radius", e.max_overlap_ratio},
      {"impact_speed_for_dt_check_m_per_s", cfg.impact_speed},
      {"final_dump", cfg.final_dump},
      {"final_checkpoint", fs::relative(final_checkpoint, dir).string()},
      {"resumed_from", resumed_from},
  };
  j.update(results);
  if (cm.rank() == 0) write_json_atomic((dir / "summary.json").string(), j);
}

nlohmann::json impact_summary(const ImpactStage& impact) {
  double err = 0;
  const double c = impact.front_speed(&err);
  nlohmann::json front = nlohmann::json::array();
  for (const auto& [t, x] : impact.front()) front.push_back({t, x});
  return {{"end_reason", impact.end_reason()},
          {"impact",
           {{"piston_strip_grains", impact.started().strip},
            {"piston_strip_movers", impact.started().strip_movers},
            {"frozen_raft_grains", impact.started().raft},
            {"peak_free_kinetic_J", impact.peak_kinetic()},
            {"front_speed_m_per_s", c},
            {"front_speed_stderr_m_per_s", err},
            {"front_time_s_x_m", front}}},
          {"sensors", impact.sensors() ? impact.sensors()->results() : nlohmann::json()},
          {"dilation", impact.dilation()}};
}

}  // namespace sid
