#include "app/campaign_estimate.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>
#include <vector>

#include "app/campaign_layout.h"
#include "campaign/campaign_cost.h"
#include "channel/prepare_spec.h"
#include "theory/contact_time.h"
#include "theory/sound_speed.h"

namespace sid {

namespace fs = std::filesystem;

namespace {

// sid's rates per core when nothing better is known (docs/performance.md, 1 rank, quiet host): the 9
// 804-grain piston impact, and the 104 574-grain settled bed (pooled median), the largest sid was measured
// on.
struct MeasuredRate {
  double grains, rate;
  const char* source;
};
constexpr MeasuredRate kSidRates[] = {
    {9804, 6.70e6, "docs/performance.md: 9 804-grain piston impact, 1 rank"},
    {104574, 6.08e6,
     "docs/performance.md: 104 574-grain settled bed, 1 rank; see docs/campaigns.md at 600k"}};
// LIGGGHTS 3.8.0 on the paper's 588 954-grain channel, 1 rank (../shared/bench/BASELINE.md, median of 3).
constexpr double kLiggghtsRate = 1.97e6;
constexpr const char* kLiggghtsRateSource = "../shared/bench/BASELINE.md: 588 954 grains, 1 rank";
// docs/scaling.md: ~30 us of messages per step, at 0.16 us per grain-step (6.2 M/s on 100k grains).
constexpr double kCommGrainSteps = 30e-6 * 6.2e6;
constexpr double kMinEfficiency = 0.8;

// The median measured rate per core of the campaign's done runs (summary.json), 0 without any.
double measured_rate(const nlohmann::json& plan, const fs::path& dir) {
  std::vector<double> r;
  for (const auto& run : plan["runs"]) {
    std::ifstream in(task_paths(dir, run["id"]).output / "summary.json");
    if (!in) continue;
    const nlohmann::json s = nlohmann::json::parse(in, nullptr, false);
    if (s.is_discarded() || !s.contains("particle_steps_per_second")) continue;
    r.push_back(s["particle_steps_per_second"].get<double>() / std::max(1, s.value("ranks", 1)));
  }
  if (r.empty()) return 0;
  std::sort(r.begin(), r.end());
  return r[r.size() / 2];
}

std::string values_text(const nlohmann::json& assignments) {
  std::string s;
  for (const auto& a : assignments)
    s += (s.empty() ? "" : ", ") + a[0].get<std::string>() + "=" + a[1].get<std::string>();
  return s.empty() ? "(base)" : s;
}

std::string human_bytes(double b) {
  char buf[32];
  const char* unit[] = {"B", "kB", "MB", "GB", "TB"};
  int k = 0;
  while (b >= 1000 && k < 4) b /= 1000, ++k;
  std::snprintf(buf, sizeof buf, "%.3g %s", b, unit[k]);
  return buf;
}

ConfigFigures figures_of(const fs::path& dir, const std::string& id) {
  return config_figures((std::stringstream() << std::ifstream(task_paths(dir, id).config).rdbuf()).str());
}

// Grains of a bed: measured once it is made, else estimated from its config.
double bed_grains(const fs::path& dir, const std::string& id, const ConfigFigures& f, bool& measured) {
  std::ifstream in(task_paths(dir, id).output / "summary.json");
  const nlohmann::json s = in ? nlohmann::json::parse(in, nullptr, false) : nlohmann::json();
  measured = s.is_object() && s.contains("grains");
  return measured ? s["grains"].get<double>() : estimated_bed_grains(f);
}

struct Bed {
  double grains = 0;
  ConfigFigures f;
};

std::map<std::string, Bed> print_beds(const nlohmann::json& plan, const fs::path& dir, std::ostream& os) {
  std::map<std::string, Bed> beds;
  for (const auto& b : plan["beds"]) {
    const std::string id = b["id"];
    const ConfigFigures f = figures_of(dir, id);
    bool m = false;
    const double n = bed_grains(dir, id, f, m);
    beds[id] = {n, f};
    char line[160];
    std::snprintf(line, sizeof line, "  %-6s %-14s %9.0f grains%-7s  ", id.c_str(),
                  b["parent"].is_null() ? "pour" : ("resettle " + b["parent"].get<std::string>()).c_str(), n,
                  m ? "" : " (est.)");
    os << line << values_text(b["assignments"]) << "\n";
  }
  return beds;
}

// Hertz contact time of two grains of the run's first species at the bed's smallest radius, at v0: the pair
// that bounds sid's time-step check (engine/time_step.h; a wall contact lasts 2^(1/5) longer).
double pair_contact_time(const ConfigFigures& run, double r_min) {
  const double m = 4.0 / 3.0 * std::numbers::pi * std::pow(r_min, 3) * run.density;
  const double e_eff = run.youngs_modulus / (2.0 * (1.0 - run.poisson_ratio * run.poisson_ratio));
  return theory::hertz_contact_time(m / 2, e_eff, r_min / 2, run.v0);
}

struct Totals {
  double particle_steps = 0, sid_hours = 0, liggghts_hours = 0, results = 0, state = 0;
};

// One run's line: steps from its end time, particle-steps, core-hours at both rates, ranks, disk.
void print_run(const nlohmann::json& run, const fs::path& dir, const Bed& bed, double rate, Totals& t,
               std::ostream& os) {
  const ConfigFigures f = figures_of(dir, run["id"]);
  const ConfigFigures& b = bed.f;
  const double L = b.channel(0), H = b.channel(2), R = b.radius;
  const double steps = impact_steps(f.steps, f.max_time, f.dt, L, H, f.v0, f.g);
  const double ps = bed.grains * steps;
  const double r_max = b.radii.empty() ? R : *std::max_element(b.radii.begin(), b.radii.end());
  const double face = halo_face_grains(bed.grains, L, 2.5 * r_max);
  const int max_ranks = std::max(1, static_cast<int>(L / (4.0 * R)));
  const int ranks = ranks_for_run(bed.grains, face, kCommGrainSteps, kMinEfficiency, max_ranks);
  const double eff = slab_efficiency(bed.grains, ranks, face, kCommGrainSteps);
  const double sid_h = core_hours(ps, rate), lig_h = core_hours(ps, kLiggghtsRate);
  const double pitch = f.pitch > 0 ? f.pitch : 4.0 * R;
  const double results = results_disk_bytes(std::ceil(L / pitch), std::ceil(H / pitch));
  const int checkpoints = f.checkpoint_every ? f.checkpoint_keep : 1;  // else only the final one
  const double state = run_disk_bytes(bed.grains, checkpoints, f.dump_every ? steps / f.dump_every : 0);
  t.particle_steps += ps;
  t.sid_hours += sid_h;
  t.liggghts_hours += lig_h;
  t.results += results;
  t.state += state;
  char line[300];
  std::snprintf(line, sizeof line,
                "  %-6s on %-5s %9.4g steps %10.4g particle-steps  core-h sid %-9.4g LIGGGHTS %-9.4g "
                "%4d ranks (%2.0f %%, %.3g h)  disk %s + %s  ",
                run["id"].get<std::string>().c_str(), run["bed"].get<std::string>().c_str(), steps, ps, sid_h,
                lig_h, ranks, 100 * eff, sid_h / (ranks * eff), human_bytes(results).c_str(),
                human_bytes(state).c_str());
  os << line << values_text(run["assignments"]);
  if (run.contains("cadence"))
    for (const auto& [key, n] : run["cadence"].items()) os << "; " << key << "=" << n.get<std::uint64_t>();
  os << "\n";
  const double tau =
      pair_contact_time(f, b.radii.empty() ? R : *std::min_element(b.radii.begin(), b.radii.end()));
  if (f.dt > 0.02 * tau)
    os << "  warning: " << run["id"].get<std::string>() << ": dt = " << f.dt << " s is " << 100 * f.dt / tau
       << " % of the Hertz contact time " << tau << " s at v0: sid run refuses above 2 %\n";
}

}  // namespace

double wave_crossing_steps(const ConfigFigures& run, const ConfigFigures& bed) {
  const double R = bed.radius, H = bed.channel(2);
  const double c0 = theory::sound_speed_at_depth(run.youngs_modulus, run.poisson_ratio, run.density, R, 0.6,
                                                 std::max(run.g, 1e-12), H);
  const double pitch = run.pitch > 0 ? run.pitch : 4.0 * R;
  return crossing_steps(pitch, std::max(run.v0, c0), run.dt);
}

double estimated_bed_grains(const ConfigFigures& bed) {
  const std::vector<double> radii = bed.radii.empty() ? std::vector<double>{bed.radius} : bed.radii;
  double sum = 0, volume = 0;
  for (std::size_t k = 0; k < radii.size(); ++k) {
    const double w =
        bed.fractions.empty() ? (k == 0 ? 1.0 : 0.0) : (k < bed.fractions.size() ? bed.fractions[k] : 0);
    sum += w;
    volume += w * 4.0 * std::numbers::pi / 3.0 * std::pow(radii[k], 3);
  }
  const double box = bed.channel(0) * bed.channel(1) * bed.channel(2);
  return preset_target_phi(bed.preset) * box / (volume / sum);
}

void print_plan(const nlohmann::json& plan, const fs::path& dir, double rate, std::ostream& os) {
  os << "campaign " << plan["name"].get<std::string>() << ": " << plan["beds"].size() << " beds, "
     << plan["runs"].size() << " runs, " << plan["ranks"].get<int>() << " rank(s) each, in " << dir.string()
     << "\n";
  const std::map<std::string, Bed> beds = print_beds(plan, dir, os);
  // Without a given or measured rate: sid's measurement on the bed size nearest (in log) the largest bed's.
  double largest = 0;
  for (const auto& [id, b] : beds) largest = std::max(largest, b.grains);
  const MeasuredRate* near = &kSidRates[0];
  for (const MeasuredRate& m : kSidRates)
    if (std::abs(std::log(m.grains / largest)) < std::abs(std::log(near->grains / largest))) near = &m;
  const double measured = measured_rate(plan, dir);
  const double r = rate > 0 ? rate : measured > 0 ? measured : near->rate;
  const char* source = rate > 0       ? "the campaign's [campaign] rate"
                       : measured > 0 ? "the median of this campaign's done runs"
                                      : near->source;
  Totals t;
  for (const auto& run : plan["runs"]) print_run(run, dir, beds.at(run["bed"].get<std::string>()), r, t, os);
  char line[700];
  std::snprintf(
      line, sizeof line,
      "total: %.4g particle-steps in %zu runs; %.4g core-hours at sid's %.3g M particle-steps/s per "
      "core (%s), %.4g core-hours at LIGGGHTS' %.3g M (%s); disk %s of results (sensors.h5, "
      "summary.json, thermo.csv) + %s of state (final checkpoint, final.dump, trajectory frames); "
      "beds not counted (their steps are known once made)\n",
      t.particle_steps, plan["runs"].size(), t.sid_hours, r / 1e6, source, t.liggghts_hours,
      kLiggghtsRate / 1e6, kLiggghtsRateSource, human_bytes(t.results).c_str(), human_bytes(t.state).c_str());
  os << line
     << "ranks: the largest power of two whose modelled efficiency (N/P) / (N/P + halo face + 190) stays >= "
        "80 %"
        " (docs/scaling.md), at most L / 4R slabs; in brackets that efficiency and the wall-clock hours of "
        "sid\n";
}

}  // namespace sid
