#include "app/prepare_command.h"

#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

#include "analysis/slice_packing.h"
#include "app/exchange_setup.h"
#include "app/format_duration.h"
#include "app/stop_signal.h"
#include "channel/channel_fill.h"
#include "decomposition/voronoi_parallel.h"
#include "engine/simulation.h"
#include "engine/time_step.h"
#include "io/checkpoint.h"
#include "io/config.h"
#include "io/liggghts_data.h"
#include "io/liggghts_dump.h"
#include "io/parallel_output.h"
#include "io/summary.h"
#include "sensors/bed_measurements.h"
#include "theory/overlap_depth.h"

namespace sid {

namespace {

constexpr double kBaseRadius = 1.25e-3;  // the paper's base grain; fill speeds scale with R / kBaseRadius

// Global settling indicators (every rank gets them).
struct GlobalSettle {
  double max_speed = 0, mean_kinetic = 0, top = 0, mean_vz = 0, unbalanced = 0;
  std::int64_t free = 0, moving = 0;  // moving: faster than the settling speed limit
};

}  // namespace

int prepare_command(const PrepareOptions& opt) {
  namespace fs = std::filesystem;
  MPI_Comm comm = MPI_COMM_WORLD;
  int rank = 0, ranks = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &ranks);
  const bool root = rank == 0;
  const bool quiet = opt.quiet || !root;
  RunConfig cfg;
  try {
    cfg = load_config(opt.config);
    if (!cfg.prepare) throw ConfigError(opt.config + ": no [prepare] table (sid prepare needs one)");
  } catch (const ConfigError& e) {
    if (root) std::cerr << "sid: error: " << e.what() << "\n";
    return 2;
  }
  const PrepareSpec& P = *cfg.prepare;
  const fs::path out =
      opt.output_dir.empty() ? fs::path(fs::path(opt.config).stem().string()) : fs::path(opt.output_dir);
  try {
    if (root) fs::create_directories(out);
    Domain& d = cfg.sim.domain;
    const double height = d.length(2);  // target bed height: the box top is the shave height
    const double base_r = cfg.species.front().radius;
    // Species in use and the largest / smallest radius.
    std::vector<double> fractions = P.fractions;
    if (fractions.empty()) fractions.assign(cfg.species.size(), 0.0), fractions[0] = 1.0;
    double r_max = 0, r_min = 1e300;
    for (std::size_t k = 0; k < cfg.species.size(); ++k)
      if (fractions[k] > 0) {
        r_max = std::max(r_max, cfg.species[k].radius);
        r_min = std::min(r_min, cfg.species[k].radius);
      }
    DataFile from;
    RestartState from_checkpoint;
    const bool from_h5 = !P.from.empty() && fs::path(P.from).extension() == ".h5";
    if (from_h5) {
      try {
        from_checkpoint = read_checkpoint(P.from, comm);
      } catch (const CheckpointError& e) {
        throw ConfigError(e.what());
      }
      r_max = 0, r_min = 1e300;
      for (double r : from_checkpoint.radius) r_max = std::max(r_max, r), r_min = std::min(r_min, r);
      for (std::int32_t sp : from_checkpoint.species)
        if (sp >= static_cast<std::int32_t>(cfg.species.size()))
          throw ConfigError(P.from + ": the bed has species " + std::to_string(sp + 1) + " but only " +
                            std::to_string(cfg.species.size()) + " [[species]]");
    } else if (!P.from.empty()) {
      try {
        std::vector<double> rho;
        for (const Species& sp : cfg.species) rho.push_back(sp.density);
        from = is_liggghts_dump(P.from) ? read_liggghts_dump_as_bed(P.from, rho) : read_liggghts_data(P.from);
      } catch (const std::runtime_error& e) {
        throw ConfigError(e.what());
      }
      if (from.atom_types > static_cast<int>(cfg.species.size()))
        throw ConfigError(P.from + ": the bed has " + std::to_string(from.atom_types) +
                          " atom types but only " + std::to_string(cfg.species.size()) + " [[species]]");
      r_max = 0, r_min = 1e300;
      for (const auto& a : from.atoms) {
        r_max = std::max(r_max, 0.5 * a.diameter);
        r_min = std::min(r_min, 0.5 * a.diameter);
      }
    }
    if (!cfg.skin_given) cfg.sim.skin = 0.5 * r_max;
    cfg.sim.lost =
        LostPolicy::kDelete;  // grains bouncing over an end wall during the fill are counted, not fatal

    // Materials of the two stages: the fill recipe, then the final material.
    InteractionParams fill_ip = cfg.interaction;
    fill_ip.friction = P.fill.friction;
    fill_ip.rolling_friction = P.fill.rolling_friction;
    fill_ip.restitution = P.fill.restitution;
    fill_ip.rolling_damping = P.fill.rolling_damping;
    const MaterialTable fill_mt(cfg.species, fill_ip), final_mt(cfg.species, cfg.interaction);
    const double speed = P.fill.speed_at_base_radius * base_r / kBaseRadius;
    const double g = cfg.sim.gravity.norm();
    // Time step: 1.5 % of the shortest Hertz contact at the fill speed (or the settling speed scale for a
    // resettle), unless [run] timestep is given.
    const double fall0 =
        std::max(0.0, 0.4 * height);  // the column top falls about this far (phi 0.39 -> 0.6)
    const double v_check = P.from.empty() ? std::sqrt(speed * speed + 2.0 * g * fall0)
                                          : std::max(0.1, std::sqrt(2.0 * g * r_max));
    if (!cfg.timestep_given)
      cfg.sim.dt = 0.015 * std::min(min_hertz_contact_time(fill_mt, r_min, cfg.sim.wall_species, v_check),
                                    min_hertz_contact_time(final_mt, r_min, cfg.sim.wall_species, v_check));
    const double dt = cfg.sim.dt;
    const std::uint64_t zero_every =
        P.zero_every > 0 ? P.zero_every : std::max<std::uint64_t>(100, static_cast<std::uint64_t>(0.01 / dt));
    const double m_ref = 4.0 / 3.0 * M_PI * r_max * r_max * r_max * cfg.species.front().density;
    const double v_tol = P.settle_max_speed > 0 ? P.settle_max_speed : 0.02 * std::sqrt(g * r_max);
    const double ke_tol = P.settle_mean_kinetic > 0 ? P.settle_mean_kinetic : 1e-4 * m_ref * g * r_max;
    const double unbalanced_tol = P.settle_unbalanced > 0 ? P.settle_unbalanced : 0.02;
    // Background damping of the settle stage (LIGGGHTS fix viscous, F -= gamma v): a tall bed otherwise rings
    // in its vertical breathing mode for many zeroing intervals. gamma = m / tau with the largest grain's
    // mass.
    const double tau_damp = P.settle_damping_time >= 0 ? P.settle_damping_time : 0.01;
    const double gamma = tau_damp > 0 ? m_ref / tau_damp : 0.0;
    const double raft = P.floor_raft > 0 ? P.floor_raft : 1.6 * base_r;

    // A preparation stopped by SIGTERM / SIGUSR1 continues from its stage checkpoint.
    const fs::path stage_file = out / "prepare_checkpoint.h5";
    std::string stage = P.from.empty() ? "fill" : "settle";
    std::uint64_t fill_steps = 0, settle_steps = 0, step_in_block = 0;
    int intervals = 0;
    double wall_before = 0;
    RestartState resumed;
    if (opt.resume) {
      CheckpointMeta meta;
      try {
        resumed = read_checkpoint(stage_file.string(), comm, &meta);
      } catch (const CheckpointError& e) {
        throw ConfigError(std::string(e.what()) +
                          " (sid prepare --resume needs the stage checkpoint of a stopped "
                          "preparation in the output directory)");
      }
      try {
        const nlohmann::json x = nlohmann::json::parse(meta.extra_json);
        stage = x.at("stage").get<std::string>();
        fill_steps = x.at("fill_steps").get<std::uint64_t>();
        settle_steps = x.at("settle_steps").get<std::uint64_t>();
        step_in_block = x.at("step_in_block").get<std::uint64_t>();
        intervals = x.at("intervals").get<int>();
        wall_before = x.at("wall_time_s").get<double>();
      } catch (const nlohmann::json::exception&) {
        throw ConfigError(stage_file.string() + ": not a sid prepare stage checkpoint (no stage record)");
      }
      if (stage != "fill" && stage != "settle")
        throw ConfigError(stage_file.string() + ": unknown preparation stage '" + stage + "'");
    }
    catch_stop_signals(true);
    Simulation sim(cfg.sim, stage == "fill" ? fill_mt : final_mt);
    const std::unique_ptr<DomainExchange> exchange = make_exchange(comm, cfg, d, r_max);
    sim.set_exchange(exchange.get());
    Communicator& cm = exchange->comm();
    auto keep = [&](const Vec3& x) { return exchange->owns(x); };
    std::int64_t placed = 0;
    FillLattice lat;
    if (P.from.empty())  // enough grains for the target height at the preset's packing (+8 % for the shave)
      lat =
          plan_fill_lattice(d, cfg.species, fractions, P.lattice_spacing, preset_target_phi(P.preset), 1.08);
    if (opt.resume) {
      sim.restore(resumed);  // exactly where the stopped preparation was, with the stage's material
      if (stage == "settle") sim.set_viscous(gamma);
      placed = static_cast<std::int64_t>(resumed.size());
    } else if (P.from.empty()) {
      placed = place_fill_lattice(sim, d, lat, cfg.species, fractions, speed, P.seed, keep);
    } else if (from_h5) {
      // The settled bed with its contact histories; the new material and density apply from here on.
      from_checkpoint.step = 0;
      from_checkpoint.time = 0;
      try {
        sim.restore(from_checkpoint);
      } catch (const std::invalid_argument& e) {
        throw ConfigError(P.from + ": " + e.what());
      }
      ParticleStore& s = sim.store();
      for (std::size_t i = 0; i < s.n_owned(); ++i) {
        const double r = s.radius[i];
        s.mass[i] = 4.0 / 3.0 * M_PI * r * r * r * cfg.species[s.species[i]].density;
      }
      sim.set_materials(final_mt);
      placed = static_cast<std::int64_t>(from_checkpoint.size());
    } else {
      for (const auto& a : from.atoms)
        if (keep(a.x)) {
          // A material swap takes the density of the new [[species]], not the file's.
          const int sp = a.type - 1;
          sim.add_particle(a.id, sp, 0.5 * a.diameter, cfg.species[sp].density, a.x, a.v, a.w);
        }
      placed = static_cast<std::int64_t>(from.atoms.size());
    }
    auto global = [&]() {
      const SettleState st = settle_state(sim);
      GlobalSettle gs;
      double top = -1e300;
      for (std::size_t i = 0; i < sim.store().n_owned(); ++i) top = std::max(top, sim.store().x[i][2]);
      gs.max_speed = cm.max_all(st.max_speed);
      gs.top = cm.max_all(top);
      const double ke = cm.sum_all_double(st.kinetic_sum);
      gs.free = cm.sum_all(static_cast<std::int64_t>(st.free_count));
      gs.mean_kinetic = gs.free > 0 ? ke / static_cast<double>(gs.free) : 0.0;
      const double vz = cm.sum_all_double(st.vz_sum);
      gs.mean_vz = gs.free > 0 ? vz / static_cast<double>(gs.free) : 0.0;
      const double fn = cm.sum_all_double(st.net_force_sum);
      const double wt = cm.sum_all_double(st.weight_sum);
      gs.unbalanced = wt > 0 ? fn / wt : 0.0;
      const std::int64_t mv = count_faster(sim, v_tol);
      gs.moving = cm.sum_all(mv);
      return gs;
    };
    if (!quiet) {
      std::printf(
          "sid prepare: %s fill of a %.4g x %.4g x %.4g m channel (%.0f R x %.0f R x %.0f R), %lld grains",
          P.from.empty() ? P.preset.c_str() : "resettle", d.length(0), d.length(1), height,
          d.length(0) / base_r, d.length(1) / base_r, height / base_r, static_cast<long long>(placed));
      std::printf(", dt = %.3g s%s\n", dt,
                  ranks > 1 ? (", " + std::to_string(ranks) + " ranks").c_str() : "");
      if (P.from.empty())
        std::printf(
            "sid prepare: fill: mu %.3g, mu_r %.3g, e %.3g, eta_r %.3g, %.3g m/s from a %.4g m column\n",
            P.fill.friction, P.fill.rolling_friction, P.fill.restitution, P.fill.rolling_damping, speed,
            lat.column_top - d.lo[2]);
      std::fflush(stdout);
    }
    std::ofstream log;
    if (root) {
      log.open(out / "prepare_log.csv", opt.resume ? std::ios::app : std::ios::trunc);
      log.precision(8);
      if (!opt.resume)
        log << "stage,step,time_s,max_speed_m_per_s,mean_kinetic_J,mean_vz_m_per_s,moving,unbalanced,"
               "top_centre_m,grains\n";
    }
    using clock = std::chrono::steady_clock;
    const auto t0 = clock::now();
    auto last_print = t0;
    double particle_steps = 0;
    std::uint64_t total_steps = 0;
    auto record = [&](const char* stage, const GlobalSettle& gs) {
      if (root)
        log << stage << "," << sim.counters().step << "," << sim.counters().time << "," << gs.max_speed << ","
            << gs.mean_kinetic << "," << gs.mean_vz << "," << gs.moving << "," << gs.unbalanced << ","
            << gs.top << "," << gs.free << std::endl;  // flushed: the log shows progress of long runs
    };
    // Runs up to n steps, printing progress with an ETA from the stage's expected length. Returns the steps
    // done: fewer than n when a stop signal reached any rank (all ranks stop at the same step).
    auto advance = [&](std::uint64_t n, const char* stage_name, double expected_total, double done_before) {
      const std::int64_t grains = cm.sum_all(static_cast<std::int64_t>(sim.store().n_owned()));
      for (std::uint64_t k = 0; k < n; ++k) {
        if (stop_requested(cm, sim.counters().step)) return k;
        sim.step();
        particle_steps += static_cast<double>(grains);
        ++total_steps;
        const auto now = clock::now();
        if (!quiet && std::chrono::duration<double>(now - last_print).count() >= cfg.progress_seconds) {
          last_print = now;
          const double el = std::chrono::duration<double>(now - t0).count();
          const double rate = particle_steps / el;
          const double left = std::max(0.0, expected_total - done_before - static_cast<double>(k + 1));
          std::printf("%s: step %llu  t = %.4g s  %.3g M particle-steps/s  stage ETA %s\n", stage_name,
                      static_cast<unsigned long long>(sim.counters().step), sim.counters().time, rate / 1e6,
                      hms(left * grains / rate).c_str());
          std::fflush(stdout);
        }
      }
      return n;
    };
    // On a stop signal: the stage checkpoint, a message, exit code 75.
    auto stop_here = [&]() {
      CheckpointMeta meta;
      meta.config_text = config_echo(cfg);
      const double wall_now = wall_before + std::chrono::duration<double>(clock::now() - t0).count();
      meta.extra_json = nlohmann::json{{"command", "prepare"},           {"stage", stage},
                                       {"fill_steps", fill_steps},       {"settle_steps", settle_steps},
                                       {"step_in_block", step_in_block}, {"intervals", intervals},
                                       {"wall_time_s", wall_now}}
                            .dump();
      write_checkpoint(stage_file.string(), sim.capture(), meta, comm);
      if (root)
        std::cerr << "sid: stop signal received: preparation checkpoint (" << stage << " stage, step "
                  << sim.counters().step << ") written to " << stage_file.string()
                  << "; continue with: sid prepare " << opt.config << " -o " << out.string() << " --resume\n";
      return kPrepareCheckpointed;
    };

    // Stage 1: the fill. The column lands when its top has fallen to the bed (top - height at `speed`).
    if (!opt.resume) sim.setup();
    if (stage == "fill") {
      const double fall = std::max(0.0, lat.column_top - (d.lo[2] + height));
      // Speed of the last grains reaching the pile, and the time they take to get there.
      const double v_arrive = std::sqrt(speed * speed + 2.0 * g * fall);
      const double expected = 1.5 * (v_arrive - speed) / std::max(g, 1e-12) / dt;
      const std::uint64_t chunk = std::max<std::uint64_t>(50, static_cast<std::uint64_t>(0.002 / dt));
      for (;;) {
        const std::uint64_t want = chunk - step_in_block;
        const std::uint64_t done =
            advance(want, "fill", expected, static_cast<double>(fill_steps + step_in_block));
        step_in_block += done;
        if (done < want) return stop_here();
        fill_steps += chunk;
        step_in_block = 0;
        const GlobalSettle gs = global();
        record("fill", gs);
        // Landed: fewer than 1 in 100 grains still move faster than a tenth of the arrival speed (a few
        // splashed grains may still fly; those above the bed are shaved, the rest land while settling).
        const std::int64_t fast = count_faster(sim, 0.1 * v_arrive);
        const std::int64_t n_fast = cm.sum_all(fast);
        // Not before the top of the column can have arrived (a column released at rest has nothing fast yet).
        const bool arrived = static_cast<double>(fill_steps) * dt >= (v_arrive - speed) / std::max(g, 1e-12);
        if (arrived && n_fast * 100 <= gs.free) break;
        if (fill_steps >= P.max_steps)
          throw std::runtime_error(
              "the fill did not land within [prepare] max_steps = " + std::to_string(P.max_steps) + " steps");
      }
      // Final material, as the decks reset e and eta_r after the pour; then shave to the target height.
      sim.set_materials(final_mt);
      sim.set_viscous(gamma);
      stage = "settle";
      if (P.shave) {
        const std::size_t gone = sim.remove_above(d.lo[2] + height);
        const std::int64_t total = cm.sum_all(static_cast<std::int64_t>(gone));
        if (!quiet)
          std::printf("sid prepare: landed after %llu steps; shaved %lld grains above %.4g m\n",
                      static_cast<unsigned long long>(fill_steps), static_cast<long long>(total),
                      d.lo[2] + height);
      }
    }

    // Stage 2: settle with the final material; velocities zeroed every zero_every steps until still.
    if (!opt.resume && !P.from.empty()) sim.set_viscous(gamma);
    bool settled = false;
    GlobalSettle gs;
    while (!settled) {
      const std::uint64_t want = zero_every - step_in_block;
      const std::uint64_t done =
          advance(want, "settle", static_cast<double>(zero_every) * std::max(3, intervals + 1),
                  static_cast<double>(settle_steps + step_in_block));
      step_in_block += done;
      if (done < want) return stop_here();
      step_in_block = 0;
      settle_steps += zero_every;
      ++intervals;
      gs = global();
      record("settle", gs);
      // A grain or two may be in flight (splashed during the fill, zeroed every interval): the criterion
      // counts grains above the speed limit instead of taking the single fastest.
      settled = gs.moving * 50 <= gs.free && gs.mean_kinetic < ke_tol && gs.unbalanced < unbalanced_tol &&
                intervals >= 3;
      if (!quiet)
        std::printf(
            "sid prepare: settle interval %d: max |v| %.3g m/s, %lld grains above %.3g m/s, mean vz %.3g "
            "m/s, "
            "mean KE %.3g J (limit %.3g), unbalanced force %.3g (limit %.3g)%s\n",
            intervals, gs.max_speed, static_cast<long long>(gs.moving), v_tol, gs.mean_vz, gs.mean_kinetic,
            ke_tol, gs.unbalanced, unbalanced_tol, settled ? "  settled" : "");
      if (settled) break;
      if (settle_steps >= P.max_steps)
        throw std::runtime_error(
            "the bed did not settle within [prepare] max_steps = " + std::to_string(P.max_steps) +
            " steps (last max |v| " + std::to_string(gs.max_speed) + " m/s)");
      // Zeroing while the bed still sinks as a whole would freeze it in mid-compaction: wait for it.
      if (std::abs(gs.mean_vz) < v_tol) sim.zero_velocities();
    }

    // The rough floor: grains in the bottom layer are frozen (the piston runs' floor raft).
    sim.set_viscous(0.0);
    {
      ParticleStore& s = sim.store();
      for (std::size_t i = 0; i < s.n_owned(); ++i)
        if (s.x[i][2] < d.lo[2] + raft) {
          s.flags[i] |= kFrozen;
          s.v[i].setZero();
          s.w[i].setZero();
        }
      sim.mark_dirty();
      sim.setup();  // lists, ghosts and forces of the final state, for the overlap measurement
    }
    catch_stop_signals(false);
    const double wall = wall_before + std::chrono::duration<double>(clock::now() - t0).count();
    // The bed with every contact history, for `[run] initial = "bed.h5"` or another `[prepare] from`.
    {
      CheckpointMeta meta;
      meta.config_text = config_echo(cfg);
      meta.extra_json = std::string("{\"command\": \"prepare\", \"preset\": \"") +
                        (P.from.empty() ? P.preset : "resettle") + "\"}";
      write_checkpoint((out / "bed.h5").string(), sim.capture(), meta, comm);
    }

    // Measurements on the gathered state: slice packing (exact sphere volumes), surface, delta0(depth).
    const DumpFrame frame = gather_frame(dump_frame(sim), cm);
    double surface = 0;
    nlohmann::json j;
    if (root) {
      std::vector<Vec3> xs;
      std::vector<double> rs;
      for (const auto& a : frame.atoms) xs.push_back(a.x), rs.push_back(a.radius);
      const double L = d.length(0), x_lo = d.lo[0] + 0.25 * L, x_hi = d.hi[0] - 0.25 * L;
      surface = surface_height(xs, rs, x_lo, x_hi);
      const double z_lo = d.lo[2] + 4 * r_max, z_hi = surface - 4 * r_max;
      const SliceProfile sp =
          slice_packing(xs, rs, x_lo, x_hi, d.length(1), d.lo[2], surface + r_max, 2 * r_max, z_lo, z_hi);
      std::ofstream pf(out / "packing_slices.csv");
      pf.precision(8);
      pf << "z_lo_m,z_hi_m,z_mid_over_R,phi\n";
      for (std::size_t k = 0; k < sp.phi.size(); ++k) {
        const double a = sp.z0 + k * sp.bin;
        pf << a << "," << a + sp.bin << "," << (a + 0.5 * sp.bin - d.lo[2]) / base_r << "," << sp.phi[k]
           << "\n";
      }
      j["phi0_slices"] = sp.phi_window;
      j["measurement_region_m"] = {{"x", {x_lo, x_hi}}, {"z", {z_lo, z_hi}}};
      j["surface_height_m"] = surface - d.lo[2];
    }
    MPI_Bcast(&surface, 1, MPI_DOUBLE, 0, comm);
    // The packing fraction the paper reports: radical Voronoi cells (Voro++) over the same region.
    VoronoiPackingOptions vo;
    vo.h_surface = surface;
    const std::vector<double> faces = exchange->slab_faces();
    const double slab_lo = faces[rank], slab_hi = faces[rank + 1];
    const ParallelVoronoi vor = parallel_voronoi_packing(sim.store(), slab_lo, slab_hi, d, comm, vo);
    if (root) {
      std::ofstream vf(out / "packing_voronoi.csv");
      vf.precision(8);
      vf << "z_lo_m,z_hi_m,z_mid_over_R,phi,cells\n";
      for (const auto& b : vor.profile.bins)
        vf << b.z_lo << "," << b.z_hi << "," << (0.5 * (b.z_lo + b.z_hi) - d.lo[2]) / base_r << "," << b.phi
           << "," << b.count << "\n";
      j["phi0"] = vor.profile.phi0;
      j["phi0_voronoi_cells"] = vor.profile.n_phi0;
      j["voronoi_ghost_width_m"] = vor.ghost_width;
    }
    // delta0 against the paper's eq. (4) with the measured bulk packing.
    const double bin = 4 * r_max;
    const int nbins = std::max(1, static_cast<int>(std::ceil((surface - d.lo[2]) / bin)));
    const double mx_lo = d.lo[0] + 0.25 * d.length(0), mx_hi = d.hi[0] - 0.25 * d.length(0);
    OverlapBins ob = pair_overlaps_by_depth(sim, surface, bin, nbins, mx_lo, mx_hi);
    cm.sum(ob.sum);
    cm.sum(ob.count);
    cm.sum(ob.stress_zz);
    const std::int64_t n_final = static_cast<std::int64_t>(frame.atoms.size());
    if (root) {
      const double phi = j["phi0"].get<double>();
      const Species& s0 = cfg.species.front();
      std::ofstream of(out / "overlap_vs_depth.csv");
      of.precision(8);
      of << "depth_lo_m,depth_hi_m,depth_mid_over_R,pairs,mean_overlap_m,mean_overlap_over_R,theory_overlap_"
            "m,"
            "sigma_zz_Pa,overburden_Pa\n";
      nlohmann::json rows = nlohmann::json::array();
      for (int k = 0; k < nbins; ++k) {
        if (ob.count[k] == 0) continue;
        const double mid = (k + 0.5) * bin;
        const double F0 = theory::overburden_force(s0.density, phi, mid, s0.radius, g);
        const double th = theory::paper_initial_overlap(s0.youngs_modulus, s0.poisson_ratio, s0.radius, F0);
        const double mean = ob.sum[k] / ob.count[k];
        // Vertical stress carried by the contacts (middle half) against the weight above, rho g phi0 depth.
        const double szz = ob.stress_zz[k] / ((mx_hi - mx_lo) * d.length(1) * bin);
        const double over = s0.density * g * phi * mid;
        of << k * bin << "," << (k + 1) * bin << "," << mid / base_r << "," << ob.count[k] << "," << mean
           << "," << mean / base_r << "," << th << "," << szz << "," << over << "\n";
        rows.push_back({{"depth_over_R", mid / base_r},
                        {"mean_overlap_m", mean},
                        {"theory_m", th},
                        {"sigma_zz_Pa", szz},
                        {"overburden_Pa", over}});
      }
      j["overlap_vs_depth"] = rows;
      // The prepared bed: data file (types = species order) and a dump with velocities and forces.
      DataFile df;
      df.lo = d.lo;
      df.hi = d.hi;
      df.hi[2] = std::max(d.hi[2], surface + 2 * r_max);
      df.atom_types = static_cast<int>(cfg.species.size());
      for (const auto& a : frame.atoms) {
        DataAtom da;
        da.id = a.id;
        da.type = a.type;
        da.diameter = 2 * a.radius;
        da.density = cfg.species[a.type - 1].density;
        da.x = a.x, da.v = a.v, da.w = a.w;
        df.atoms.push_back(da);
      }
      write_liggghts_data((out / "bed.data").string(), df, "sid prepare " + P.preset + " bed");
      write_dump((out / "bed.dump").string(), frame);
      // How a run uses it: the bed plus the frozen floor raft.
      std::ofstream sn(out / "use_this_bed.toml");
      sn << "# Start a sid run from this bed: append to the run's config.\n"
         << "# bed.h5 carries every contact history and the frozen floor raft:\n[run]\ninitial = \""
         << fs::absolute(out / "bed.h5").string() << "\"\n\n"
         << "# Or the LIGGGHTS data file (no histories); then freeze the floor raft yourself:\n"
         << "# initial = \"" << fs::absolute(out / "bed.data").string() << "\"\n# [[set]]\n# region = ["
         << d.lo[0] << ", " << d.hi[0] << ", " << d.lo[1] << ", " << d.hi[1] << ", " << d.lo[2] - 1.0 << ", "
         << d.lo[2] + raft << "]\n# frozen = true\n";
      j["sid_version"] = "0.1.0";
      j["config"] = fs::absolute(opt.config).string();
      j["preset"] = P.from.empty() ? P.preset : "resettle";
      j["target_phi0"] = P.from.empty() ? preset_target_phi(P.preset) : 0.0;
      j["grains"] = n_final;
      j["ranks"] = ranks;
      j["timestep_s"] = dt;
      j["fill_steps"] = fill_steps;
      j["settle_steps"] = settle_steps;
      j["settle_intervals"] = intervals;
      j["final_max_speed_m_per_s"] = gs.max_speed;
      j["final_mean_kinetic_J"] = gs.mean_kinetic;
      j["final_unbalanced_force"] = gs.unbalanced;
      j["floor_raft_m"] = raft;
      j["wall_time_s"] = wall;
      j["particle_steps_per_second"] = wall > 0 ? particle_steps / wall : 0.0;
      j["lost_grains"] = static_cast<std::int64_t>(placed) - n_final;
      write_json_atomic((out / "summary.json").string(), j);
      fs::remove(stage_file);  // finished: the stage checkpoint is superseded by bed.h5
      if (!quiet)
        std::printf(
            "sid prepare: %lld grains, Voronoi phi0 (middle half) = %.4f (slices %.4f), surface at %.4g m "
            "(%.1f R); %llu steps in %s; results in %s\n",
            static_cast<long long>(n_final), phi, j["phi0_slices"].get<double>(), surface - d.lo[2],
            (surface - d.lo[2]) / base_r, static_cast<unsigned long long>(total_steps), hms(wall).c_str(),
            out.string().c_str());
    }
    return 0;
  } catch (const ConfigError& e) {
    if (root) std::cerr << "sid: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "sid: error (rank " << rank << "): " << e.what() << "\n";
    if (ranks > 1) MPI_Abort(comm, 1);
    return 1;
  }
}

}  // namespace sid
