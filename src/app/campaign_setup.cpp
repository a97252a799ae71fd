#include "app/campaign_setup.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

#include "app/campaign_estimate.h"
#include "app/campaign_layout.h"
#include "campaign/campaign_cost.h"
#include "channel/prepare_spec.h"
#include "io/config.h"
#include "io/summary.h"

namespace sid {

namespace fs = std::filesystem;

namespace {

// sid's impact-run rate per core (docs/performance.md: 9 804-grain piston impact, 1 rank, 6.70 M/s).
constexpr double kMeasuredImpactRate = 6.70e6;

nlohmann::json pairs(const RunPoint& p) {
  nlohmann::json a = nlohmann::json::array();
  for (const Assignment& x : p) a.push_back({x.key, x.value});
  return a;
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void write_config(const fs::path& dir, const std::string& id, const std::string& text) {
  const TaskPaths t = task_paths(dir, id);
  if (fs::exists(t.config) && read_text(t.config) != text && fs::exists(t.output))
    throw ConfigError(t.config.string() +
                      ": this task already has outputs made from a different configuration "
                      "(the campaign or its base files changed): use another campaign directory or remove " +
                      t.dir.string());
  fs::create_directories(t.dir);
  if (!fs::exists(t.config) || read_text(t.config) != text) std::ofstream(t.config) << text;
}

std::string quoted(const std::string& s) {
  return "\"" + s + "\"";
}

}  // namespace

std::string sid_executable() {
  return fs::read_symlink("/proc/self/exe").string();
}

nlohmann::json materialize_campaign(const CampaignSpec& spec, const fs::path& dir) {
  const CampaignPlan plan =
      plan_campaign(expand_sweeps(spec.sweeps), spec.preparation, base_value_test(spec.bed));
  nlohmann::json j = {{"name", spec.name},
                      {"campaign_file", fs::absolute(spec.path).string()},
                      {"sid", sid_executable()},
                      {"ranks", spec.ranks},
                      {"preparation", spec.preparation == Preparation::kResettle ? "resettle" : "repour"},
                      {"rate", spec.rate},
                      {"slurm",
                       {{"partition", spec.slurm.partition},
                        {"account", spec.slurm.account},
                        {"time", spec.slurm.time},
                        {"prepare_time", spec.slurm.prepare_time},
                        {"signal_seconds", spec.slurm.signal_seconds},
                        {"options", spec.slurm.options}}},
                      {"beds", nlohmann::json::array()},
                      {"runs", nlohmann::json::array()}};
  fs::create_directories(dir);
  std::vector<ConfigFigures> bed_figures;
  for (const BedPlan& b : plan.beds) {
    RunPoint over;
    if (b.parent >= 0)
      over.push_back({"prepare.from", quoted("../" + plan.beds[b.parent].id + "/bed/bed.h5")});
    const std::string text = configured_toml(spec.bed, b.assignments, over);
    write_config(dir, b.id, text);
    bed_figures.push_back(config_figures(text));
    j["beds"].push_back(
        {{"id", b.id},
         {"parent", b.parent >= 0 ? nlohmann::json(plan.beds[b.parent].id) : nlohmann::json()},
         {"assignments", pairs(b.assignments)}});
  }
  // [cadence] intervals are given for the base run on the base bed; each run keeps their number of crossings.
  const double base_crossing = spec.cadence.empty()
                                   ? 0
                                   : wave_crossing_steps(config_figures(configured_toml(spec.run, {}, {})),
                                                         config_figures(configured_toml(spec.bed, {}, {})));
  const std::vector<int> block = sweep_block_of_runs(spec.sweeps);
  for (std::size_t k = 0; k < plan.runs.size(); ++k) {
    const RunPlan& r = plan.runs[k];
    const std::string bed = plan.beds[r.bed].id;
    RunPoint over{{"run.initial", quoted("../../beds/" + bed + "/bed/bed.h5")}};
    nlohmann::json cadence = nlohmann::json::object();
    if (!spec.cadence.empty()) {
      const ConfigFigures f = config_figures(configured_toml(spec.run, run_assignments(r.point), over));
      const double crossing = wave_crossing_steps(f, bed_figures[r.bed]);
      for (const auto& [key, steps] : spec.cadence) {
        const std::uint64_t n = scaled_cadence(steps, base_crossing, crossing);
        over.push_back({key, std::to_string(n)});
        cadence[key] = n;
      }
    }
    write_config(dir, r.id, configured_toml(spec.run, run_assignments(r.point), over));
    j["runs"].push_back({{"id", r.id},
                         {"bed", bed},
                         {"sweep", block[k] >= 0 ? nlohmann::json(block[k]) : nlohmann::json()},
                         {"assignments", pairs(r.point)},
                         {"cadence", cadence}});
  }
  write_json_atomic((dir / "campaign.json").string(), j);
  return j;
}

}  // namespace sid
