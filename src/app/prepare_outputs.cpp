#include "app/prepare_outputs.h"

#include <cmath>
#include <cstdio>

#include "analysis/slice_packing.h"
#include "app/simulation_checkpoint.h"
#include "decomposition/voronoi_parallel.h"
#include "engine/format_duration.h"
#include "io/checkpoint.h"
#include "io/liggghts_data.h"
#include "io/liggghts_dump.h"
#include "io/parallel_output.h"
#include "io/summary.h"
#include "sensors/bed_measurements.h"
#include "theory/overlap_depth.h"

namespace sid {

namespace fs = std::filesystem;

PrepareLog::PrepareLog(const fs::path& dir, const Simulation& sim, Communicator& cm, bool append)
    : sim_(sim), cm_(cm) {
  const bool root = cm.rank() == 0;
  if (!root) return;
  log_.open(dir / "prepare_log.csv", append ? std::ios::app : std::ios::trunc);
  log_.precision(8);
  if (!append)
    log_ << "stage,step,time_s,max_speed_m_per_s,mean_kinetic_J,mean_vz_m_per_s,moving,unbalanced,"
            "top_centre_m,grains,sxx_over_szz_lower,szz_over_weight_lower,sxx_over_szz_middle,"
            "szz_over_weight_middle,sxx_over_szz_upper,szz_over_weight_upper\n";
}

void PrepareLog::operator()(const char* stage, const GlobalSettle& gs) {
  // The stress state in thirds of the bed (middle half of the length): the lateral ratio the contacts lock in
  // and the share of the weight above they carry (docs/preparation.md reads the fill and settle from these).
  const Domain& d = sim_.settings().domain;
  const double xl = d.lo[0] + 0.25 * d.length(0), xh = d.hi[0] - 0.25 * d.length(0);
  StressBands b = stress_bands(sim_, d.lo[2], gs.top, 3, xl, xh);
  cm_.sum(b.stress_zz);
  cm_.sum(b.stress_xx);
  cm_.sum(b.weight_above);
  const double h = (gs.top - d.lo[2]) / 3, vol = (xh - xl) * d.length(1) * h;
  const double area = d.length(0) * d.length(1);
  std::string bands;
  for (int k = 0; k < 3; ++k) {
    char cell[64] = ",nan,nan";  // no contacts in the band yet (the column still falling)
    if (b.stress_zz[k] != 0 && b.weight_above[k] > 0)
      std::snprintf(cell, sizeof cell, ",%.6g,%.6g", b.stress_xx[k] / b.stress_zz[k],
                    b.stress_zz[k] / vol / (b.weight_above[k] / area));
    bands += cell;
  }
  if (!log_.is_open()) return;
  log_ << stage << "," << sim_.counters().step << "," << sim_.counters().time << "," << gs.max_speed << ","
       << gs.mean_kinetic << "," << gs.mean_vz << "," << gs.moving << "," << gs.unbalanced << "," << gs.top
       << "," << gs.free << bands << std::endl;
}

std::string stage_checkpoint_path(const fs::path& dir) {
  return (dir / "prepare_checkpoint.h5").string();
}

void write_stage_checkpoint(const fs::path& dir, const RunConfig& cfg, const Simulation& sim,
                            const Runner& runner, std::int64_t placed, MPI_Comm comm) {
  CheckpointMeta meta;
  meta.config_text = config_echo(cfg);
  meta.extra_json =
      nlohmann::json{{"command", "prepare"}, {"runner", runner.state()}, {"placed", placed}}.dump();
  write_simulation_checkpoint(stage_checkpoint_path(dir), sim, meta, comm);
}

namespace {

// Slice packing (exact sphere volumes) over the middle half of the channel, and the free surface.
double measure_slices(const fs::path& dir, const RunConfig& cfg, double r_max, const DumpFrame& frame,
                      nlohmann::json& j) {
  const Domain& d = cfg.sim.domain;
  const double base_r = cfg.species.front().radius;
  std::vector<Vec3> xs;
  std::vector<double> rs;
  for (const auto& a : frame.atoms) xs.push_back(a.x), rs.push_back(a.radius);
  const double L = d.length(0), x_lo = d.lo[0] + 0.25 * L, x_hi = d.hi[0] - 0.25 * L;
  const double surface = surface_height(xs, rs, x_lo, x_hi);
  const double z_lo = d.lo[2] + 4 * r_max, z_hi = surface - 4 * r_max;
  const SliceProfile sp =
      slice_packing(xs, rs, x_lo, x_hi, d.length(1), d.lo[2], surface + r_max, 2 * r_max, z_lo, z_hi);
  std::ofstream pf(dir / "packing_slices.csv");
  pf.precision(8);
  pf << "z_lo_m,z_hi_m,z_mid_over_R,phi\n";
  for (std::size_t k = 0; k < sp.phi.size(); ++k) {
    const double a = sp.z0 + k * sp.bin;
    pf << a << "," << a + sp.bin << "," << (a + 0.5 * sp.bin - d.lo[2]) / base_r << "," << sp.phi[k] << "\n";
  }
  j["phi0_slices"] = sp.phi_window;
  j["measurement_region_m"] = {{"x", {x_lo, x_hi}}, {"z", {z_lo, z_hi}}};
  j["surface_height_m"] = surface - d.lo[2];
  return surface;
}

// The packing fraction the paper reports: radical Voronoi cells (Voro++) over the same region.
void measure_voronoi(const fs::path& dir, const RunConfig& cfg, const Simulation& sim, DomainExchange& ex,
                     MPI_Comm comm, double surface, nlohmann::json& j) {
  const Domain& d = cfg.sim.domain;
  VoronoiPackingOptions vo;
  vo.h_surface = surface;
  const std::vector<double> faces = ex.slab_faces();
  const int rank = ex.comm().rank();
  const ParallelVoronoi vor =
      parallel_voronoi_packing(sim.store(), faces[rank], faces[rank + 1], d, comm, vo);
  if (rank != 0) return;
  std::ofstream vf(dir / "packing_voronoi.csv");
  vf.precision(8);
  vf << "z_lo_m,z_hi_m,z_mid_over_R,phi,cells\n";
  for (const auto& b : vor.profile.bins)
    vf << b.z_lo << "," << b.z_hi << "," << (0.5 * (b.z_lo + b.z_hi) - d.lo[2]) / cfg.species.front().radius
       << "," << b.phi << "," << b.count << "\n";
  j["phi0"] = vor.profile.phi0;
  j["phi0_voronoi_cells"] = vor.profile.n_phi0;
  j["voronoi_ghost_width_m"] = vor.ghost_width;
}

// delta0 against the paper's eq. (4) with the measured bulk packing, and the vertical stress the contacts
// carry (middle half) against the weight above, rho g phi0 depth.
void measure_overlaps(const fs::path& dir, const RunConfig& cfg, const PreparePlan& plan,
                      const Simulation& sim, Communicator& cm, double surface, nlohmann::json& j) {
  const Domain& d = cfg.sim.domain;
  const double bin = 4 * plan.r_max, base_r = cfg.species.front().radius;
  const int nbins = std::max(1, static_cast<int>(std::ceil((surface - d.lo[2]) / bin)));
  const double mx_lo = d.lo[0] + 0.25 * d.length(0), mx_hi = d.hi[0] - 0.25 * d.length(0);
  OverlapBins ob = pair_overlaps_by_depth(sim, surface, bin, nbins, mx_lo, mx_hi);
  cm.sum(ob.sum);
  cm.sum(ob.count);
  cm.sum(ob.stress_zz);
  cm.sum(ob.stress_xx);
  cm.sum(ob.stress_zz_whole);
  if (cm.rank() != 0) return;
  const double phi = j["phi0"].get<double>();
  const Species& s0 = cfg.species.front();
  std::ofstream of(dir / "overlap_vs_depth.csv");
  of.precision(8);
  of << "depth_lo_m,depth_hi_m,depth_mid_over_R,pairs,mean_overlap_m,mean_overlap_over_R,theory_overlap_m,"
        "sigma_zz_Pa,overburden_Pa,sigma_xx_Pa,sigma_zz_whole_length_Pa\n";
  nlohmann::json rows = nlohmann::json::array();
  for (int k = 0; k < nbins; ++k) {
    if (ob.count[k] == 0) continue;
    const double mid = (k + 0.5) * bin;
    const double F0 = theory::overburden_force(s0.density, phi, mid, s0.radius, plan.gravity);
    const double th = theory::paper_initial_overlap(s0.youngs_modulus, s0.poisson_ratio, s0.radius, F0);
    const double mean = ob.sum[k] / ob.count[k];
    const double szz = ob.stress_zz[k] / ((mx_hi - mx_lo) * d.length(1) * bin);
    const double over = s0.density * plan.gravity * phi * mid;
    const double sxx = ob.stress_xx[k] / ((mx_hi - mx_lo) * d.length(1) * bin);
    const double szz_all = ob.stress_zz_whole[k] / (d.length(0) * d.length(1) * bin);
    of << k * bin << "," << (k + 1) * bin << "," << mid / base_r << "," << ob.count[k] << "," << mean << ","
       << mean / base_r << "," << th << "," << szz << "," << over << "," << sxx << "," << szz_all << "\n";
    rows.push_back({{"depth_over_R", mid / base_r},
                    {"mean_overlap_m", mean},
                    {"theory_m", th},
                    {"sigma_zz_Pa", szz},
                    {"overburden_Pa", over}});
  }
  j["overlap_vs_depth"] = rows;
}

// The bed as a LIGGGHTS data file (types = species order), a dump with velocities and forces, and how a run
// uses it (bed.h5 with histories and the frozen raft, or the data file without).
void write_bed_files(const fs::path& dir, const RunConfig& cfg, const PreparePlan& plan,
                     const DumpFrame& frame, double surface, const std::string& preset) {
  const Domain& d = cfg.sim.domain;
  DataFile df;
  df.lo = d.lo;
  df.hi = d.hi;
  df.hi[2] = std::max(d.hi[2], surface + 2 * plan.r_max);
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
  write_liggghts_data((dir / "bed.data").string(), df, "sid prepare " + preset + " bed");
  write_dump((dir / "bed.dump").string(), frame);
  std::ofstream sn(dir / "use_this_bed.toml");
  sn << "# Start a sid run from this bed: append to the run's config.\n"
     << "# bed.h5 carries every contact history and the frozen floor raft:\n[run]\ninitial = \""
     << fs::absolute(dir / "bed.h5").string() << "\"\n\n"
     << "# Or the LIGGGHTS data file (no histories); then freeze the floor raft yourself:\n"
     << "# initial = \"" << fs::absolute(dir / "bed.data").string() << "\"\n# [[set]]\n# region = ["
     << d.lo[0] << ", " << d.hi[0] << ", " << d.lo[1] << ", " << d.hi[1] << ", " << d.lo[2] - 1.0 << ", "
     << d.lo[2] + plan.raft << "]\n# frozen = true\n";
}

}  // namespace

void write_prepared_bed(const fs::path& dir, const RunConfig& cfg, const PreparePlan& plan,
                        const Simulation& sim, DomainExchange& ex, MPI_Comm comm, const Runner& runner,
                        const PrepareRecord& rec, bool quiet) {
  Communicator& cm = ex.comm();
  const bool root = cm.rank() == 0;
  {  // the bed with every contact history, for `[run] initial = "bed.h5"` or another `[prepare] from`
    CheckpointMeta meta;
    meta.config_text = config_echo(cfg);
    meta.extra_json = nlohmann::json{
        {"command", "prepare"},
        {"preset", rec.preset},
        {"bed_preset", rec.bed_preset},
        {"fill_recipe",
         rec.fill_recipe}}.dump();
    write_simulation_checkpoint((dir / "bed.h5").string(), sim, meta, comm);
  }
  const DumpFrame frame = gather_frame(dump_frame(sim), cm);
  double surface = 0;
  nlohmann::json j;
  if (root) surface = measure_slices(dir, cfg, plan.r_max, frame, j);
  MPI_Bcast(&surface, 1, MPI_DOUBLE, 0, comm);
  measure_voronoi(dir, cfg, sim, ex, comm, surface, j);
  measure_overlaps(dir, cfg, plan, sim, cm, surface, j);
  if (!root) return;
  write_bed_files(dir, cfg, plan, frame, surface, rec.preset);
  const Domain& d = cfg.sim.domain;
  const std::int64_t n_final = static_cast<std::int64_t>(frame.atoms.size());
  const double wall = runner.wall_seconds(), process = runner.process_wall_seconds();
  j["sid_version"] = "0.1.0";
  j["config"] = fs::absolute(rec.config_path).string();
  j["preset"] = rec.preset;
  j["target_phi0"] = rec.target_phi;
  j["grains"] = n_final;
  j["ranks"] = cm.size();
  j["timestep_s"] = plan.dt;
  j["timestep_rest_s"] = plan.dt_rest;  // fill rest, relax and settle
  j["bed_preset"] = rec.bed_preset;
  j["fill_recipe"] = rec.fill_recipe;
  j["fill_steps"] = rec.fill_steps;
  j["relax_steps"] = rec.relax_steps;
  j["settle_steps"] = rec.settle_steps;
  j["settle_intervals"] = rec.intervals;
  j["final_max_speed_m_per_s"] = rec.last.max_speed;
  j["final_mean_kinetic_J"] = rec.last.mean_kinetic;
  j["final_unbalanced_force"] = rec.last.unbalanced;
  j["floor_raft_m"] = plan.raft;
  j["wall_time_s"] = wall;
  j["particle_steps_per_second"] = process > 0 ? runner.particle_steps() / process : 0.0;
  j["lost_grains"] = rec.placed - n_final;
  write_json_atomic((dir / "summary.json").string(), j);
  fs::remove(stage_checkpoint_path(dir));  // finished: the stage checkpoint is superseded by bed.h5
  if (!quiet) {
    const double base_r = cfg.species.front().radius;
    std::printf(
        "sid prepare: %lld grains, Voronoi phi0 (middle half) = %.4f (slices %.4f), surface at %.4g m "
        "(%.1f R); %llu steps in %s; results in %s\n",
        static_cast<long long>(n_final), j["phi0"].get<double>(), j["phi0_slices"].get<double>(),
        surface - d.lo[2], (surface - d.lo[2]) / base_r,
        static_cast<unsigned long long>(runner.steps_taken()), hms(wall).c_str(), dir.string().c_str());
  }
}

}  // namespace sid
