#include "app/prepare_command.h"

#include <cstdio>
#include <filesystem>
#include <iostream>

#include "app/command_errors.h"
#include "app/exchange_setup.h"
#include "app/prepare_outputs.h"
#include "app/prepare_start.h"
#include "channel/settle_stages.h"
#include "engine/runner.h"
#include "engine/stop_signal.h"

namespace sid {

namespace {

namespace fs = std::filesystem;

// The stage checkpoint of a stopped preparation and the runner state inside it.
StartState read_stage_checkpoint(const fs::path& out, const RunConfig& cfg, MPI_Comm comm,
                                 nlohmann::json& runner, std::int64_t& placed) {
  const std::string path = stage_checkpoint_path(out);
  StartState st;
  try {
    st = read_checkpoint_start(path, cfg.species, comm);
    const nlohmann::json x = nlohmann::json::parse(st.meta.extra_json);
    runner = x.at("runner");
    placed = x.at("placed").get<std::int64_t>();
  } catch (const ConfigError& e) {
    throw ConfigError(std::string(e.what()) +
                      " (sid prepare --resume needs the stage checkpoint of a stopped preparation in the "
                      "output directory)");
  } catch (const nlohmann::json::exception&) {
    throw ConfigError(path + ": not a sid prepare stage checkpoint (no runner record)");
  }
  return st;
}

// A resettle keeps the bed's channel (the rule of every command that reads a bed); a size the config gives
// that is not the bed's would be a new channel, which is poured, not resettled.
void take_bed_channel(RunConfig& cfg, StartState& from, bool quiet) {
  adopt_bed_geometry(cfg, from);
  const BedGeometry& g = from.geometry;
  if (!g.differs.empty()) {
    std::string what;
    for (const std::string& s : g.differs) what += (what.empty() ? "" : "; ") + s;
    throw ConfigError(cfg.path + ": [prepare] from = \"" + cfg.prepare->from +
                      "\": the config sizes a channel that is not the bed's: " + what +
                      ". A resettle keeps the bed's channel: drop size_in_radii / [domain] length, width, "
                      "height to take the bed's box, or drop `from` to pour a new channel of this size");
  }
  if (!quiet)
    std::printf("sid prepare: resettle in the bed's channel: %s\n", describe_bed_geometry(cfg, g).c_str());
}

// What a bed's pour recorded about itself (bed.h5 of sid prepare); empty for data files and older beds.
nlohmann::json bed_record(const StartState& from) {
  if (from.meta.extra_json.empty()) return nlohmann::json::object();
  const nlohmann::json j = nlohmann::json::parse(from.meta.extra_json, nullptr, false);
  return j.is_object() ? j : nlohmann::json::object();
}

// The friction a resettle relaxes at: the config's recipe when it gives a preset or fill_* keys, else the
// one the bed was poured with, else the medium preset's. Says which.
FillRecipe resettle_recipe(const PrepareSpec& P, const nlohmann::json& bed, bool quiet) {
  const std::optional<FillRecipe> recorded = recipe_from_json(bed.value("fill_recipe", nlohmann::json{}));
  const FillRecipe r = P.fill_given || !recorded ? P.fill : *recorded;
  const char* whose = P.fill_given ? "the config's [prepare] recipe"
                      : recorded   ? "the bed's fill recipe"
                                   : "the medium preset's recipe (the bed records none)";
  if (!quiet)
    std::printf("sid prepare: relax at %s: mu %.3g, mu_r %.3g, e %.3g, eta_r %.3g, then the final material\n",
                whose, r.friction, r.rolling_friction, r.restitution, r.rolling_damping);
  return r;
}

void print_banner(const RunConfig& cfg, const PreparePlan& plan, const FillLattice& lat, std::int64_t placed,
                  int ranks) {
  const PrepareSpec& P = *cfg.prepare;
  const Domain& d = cfg.sim.domain;
  const double base_r = cfg.species.front().radius;
  std::printf("sid prepare: %s of a %.4g x %.4g x %.4g m channel (%.0f R x %.0f R x %.0f R), %lld grains",
              P.from.empty() ? (P.preset + " fill").c_str() : "resettle", d.length(0), d.length(1),
              plan.height, d.length(0) / base_r, d.length(1) / base_r, plan.height / base_r,
              static_cast<long long>(placed));
  std::printf(", dt = %.3g s", plan.dt);
  if (plan.dt_rest != plan.dt) std::printf(" (%.3g s once landed)", plan.dt_rest);
  std::printf("%s\n", ranks > 1 ? (", " + std::to_string(ranks) + " ranks").c_str() : "");
  if (P.from.empty())
    std::printf("sid prepare: fill: mu %.3g, mu_r %.3g, e %.3g, eta_r %.3g, %.3g m/s from a %.4g m column\n",
                P.fill.friction, P.fill.rolling_friction, P.fill.restitution, P.fill.rolling_damping,
                plan.speed, lat.column_top - d.lo[2]);
  std::fflush(stdout);
}

}  // namespace

int prepare_command(const PrepareOptions& opt, MPI_Comm comm) {
  return run_reporting_errors(comm, [&]() -> int {
    int rank = 0;
    MPI_Comm_rank(comm, &rank);
    const bool root = rank == 0, quiet = opt.quiet || !root;
    RunConfig cfg = load_config(opt.config);
    if (!cfg.prepare) throw ConfigError(opt.config + ": no [prepare] table (sid prepare needs one)");
    const PrepareSpec& P = *cfg.prepare;
    const fs::path out =
        opt.output_dir.empty() ? fs::path(fs::path(opt.config).stem().string()) : fs::path(opt.output_dir);
    if (root) fs::create_directories(out);
    Domain& d = cfg.sim.domain;
    // The grains: a new fill of the species in use, or an existing bed to resettle.
    StartState from = P.from.empty() ? StartState{} : read_bed_file(P.from, cfg.species, comm);
    if (!P.from.empty()) take_bed_channel(cfg, from, quiet);
    if (P.from.empty()) fill_radii(cfg, from.r_min, from.r_max);
    if (!cfg.skin_given) cfg.sim.skin = 0.5 * from.r_max;
    cfg.sim.lost = LostPolicy::kDelete;  // grains bouncing over an end wall during the fill are counted
    // Materials of the two stages: the fill recipe (a resettle: the one its bed was poured with), then the
    // final material.
    const nlohmann::json bed = bed_record(from);
    const FillRecipe recipe = P.from.empty() ? P.fill : resettle_recipe(P, bed, quiet);
    const MaterialTable fill_mt(cfg.species, fill_interaction(cfg.interaction, recipe));
    const MaterialTable final_mt(cfg.species, cfg.interaction);
    const PreparePlan plan =
        plan_preparation(P, cfg.species, d, cfg.sim.gravity.norm(), fill_mt, final_mt, cfg.sim.wall_species,
                         from.r_min, from.r_max, cfg.timestep_given ? cfg.sim.dt : 0.0);
    cfg.sim.dt = plan.dt;
    // A preparation stopped by SIGTERM / SIGUSR1 continues from its stage checkpoint.
    nlohmann::json runner_state;
    std::int64_t placed = 0;  // grains at the start of the fill or resettle (a resumed one: as it was then)
    StartState resumed =
        opt.resume ? read_stage_checkpoint(out, cfg, comm, runner_state, placed) : StartState{};
    const std::string first_stage = P.from.empty() ? "fill" : "relax";
    const std::string stage = opt.resume ? runner_state.value("stage", first_stage) : first_stage;
    const bool filling = stage == "fill" || stage == "relax";
    StopSignalScope stop_signals;
    Simulation sim(cfg.sim, filling ? fill_mt : final_mt);
    const std::unique_ptr<DomainExchange> exchange = make_exchange(comm, cfg, d, from.r_max);
    sim.set_exchange(exchange.get());
    Communicator& cm = exchange->comm();
    // Enough grains for the target height at the preset's packing (+8 % for the shave).
    const FillLattice lat = P.from.empty()
                                ? plan_fill_lattice(d, cfg.species, fill_fractions(cfg), P.lattice_spacing,
                                                    preset_target_phi(P.preset), 1.08)
                                : FillLattice{};
    const std::int64_t in_store =
        place_prepare_start(sim, *exchange, cfg, plan, lat, from, opt.resume ? &resumed : nullptr, final_mt);
    release_start_particles(from);  // the store holds them now
    release_start_particles(resumed);
    if (!opt.resume) placed = in_store;
    if (!quiet) print_banner(cfg, plan, lat, in_store, cm.size());
    PrepareLog log(out, sim, cm, opt.resume);
    auto log_row = [&log](const char* stage, const GlobalSettle& gs) { log(stage, gs); };
    FillStage fill(plan, lat.column_top, d.lo[2], final_mt, P.shave, cm, log_row, quiet);
    RelaxStage relax(plan, fill_mt, final_mt, cm, log_row, quiet);
    SettleStage settle(plan, cm, log_row, quiet);
    // A resettle repeats a pour's last two steps with the new grain: at rest at the fill friction (relax),
    // then settled with the final material (docs/preparation.md, issue 15).
    Runner runner(sim, cm, RunnerOptions{quiet, cfg.progress_seconds});
    runner.add_stage(P.from.empty() ? static_cast<Stage&>(fill) : relax);
    runner.add_stage(settle);
    try {
      if (opt.resume) runner.restore(runner_state);
    } catch (const std::invalid_argument& e) {
      throw ConfigError(stage_checkpoint_path(out) + ": " + e.what());
    }
    if (!opt.resume) sim.setup();
    if (runner.run() == Runner::Outcome::kStopped) {
      write_stage_checkpoint(out, cfg, sim, runner, placed, comm);
      if (root)
        std::cerr << "sid: stop signal received: preparation checkpoint ("
                  << runner.state()["stage"].get<std::string>() << " stage, step " << sim.counters().step
                  << ") written to " << stage_checkpoint_path(out) << "; continue with: sid prepare "
                  << opt.config << " -o " << out.string() << " --resume\n";
      return kPrepareCheckpointed;
    }
    stop_signals.release();
    freeze_floor_raft(sim, d.lo[2], plan.raft);  // the rough floor of the piston runs
    PrepareRecord rec;
    rec.config_path = opt.config;
    rec.preset = P.from.empty() ? P.preset : "resettle";
    rec.target_phi = P.from.empty() ? preset_target_phi(P.preset) : 0.0;
    rec.placed = placed;
    rec.fill_steps = fill.steps();
    rec.settle_steps = settle.steps();
    rec.intervals = settle.intervals();
    rec.last = settle.last();
    rec.fill_recipe = recipe_json(recipe);
    rec.bed_preset = P.from.empty() ? P.preset : (P.fill_given ? P.preset : bed.value("bed_preset", ""));
    rec.relax_steps = relax.steps();
    write_prepared_bed(out, cfg, plan, sim, *exchange, comm, runner, rec, quiet);
    return 0;
  });
}

}  // namespace sid
