#include "app/campaign_setup.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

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
  const CampaignPlan plan = plan_campaign(expand_sweeps(spec.sweeps), spec.preparation);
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
  for (const BedPlan& b : plan.beds) {
    RunPoint over;
    if (b.parent >= 0)
      over.push_back({"prepare.from", quoted("../" + plan.beds[b.parent].id + "/bed/bed.h5")});
    write_config(dir, b.id, configured_toml(spec.bed, b.assignments, over));
    j["beds"].push_back(
        {{"id", b.id},
         {"parent", b.parent >= 0 ? nlohmann::json(plan.beds[b.parent].id) : nlohmann::json()},
         {"assignments", pairs(b.assignments)}});
  }
  const std::vector<int> block = sweep_block_of_runs(spec.sweeps);
  for (std::size_t k = 0; k < plan.runs.size(); ++k) {
    const RunPlan& r = plan.runs[k];
    const std::string bed = plan.beds[r.bed].id;
    const RunPoint over{{"run.initial", quoted("../../beds/" + bed + "/bed/bed.h5")}};
    write_config(dir, r.id, configured_toml(spec.run, run_assignments(r.point), over));
    j["runs"].push_back({{"id", r.id},
                         {"bed", bed},
                         {"sweep", block[k] >= 0 ? nlohmann::json(block[k]) : nlohmann::json()},
                         {"assignments", pairs(r.point)}});
  }
  write_json_atomic((dir / "campaign.json").string(), j);
  return j;
}

namespace {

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

// Grains of a bed: measured once it is made, else from its size and its preset's packing.
double bed_grains(const fs::path& dir, const std::string& id, const ConfigFigures& f, bool& measured) {
  std::ifstream in(task_paths(dir, id).output / "summary.json");
  const nlohmann::json s = in ? nlohmann::json::parse(in, nullptr, false) : nlohmann::json();
  measured = s.is_object() && s.contains("grains");
  if (measured) return s["grains"].get<double>();
  return grains_in_channel(f.size_R[0], f.size_R[1], f.size_R[2], preset_target_phi(f.preset));
}

}  // namespace

void print_plan(const nlohmann::json& plan, const fs::path& dir, double rate, std::ostream& os) {
  const double measured = measured_rate(plan, dir);
  const double r = rate > 0 ? rate : measured > 0 ? measured : kMeasuredImpactRate;
  const char* source = rate > 0       ? "the campaign's [campaign] rate"
                       : measured > 0 ? "the median of this campaign's done runs"
                                      : "docs/performance.md (9 804-grain impact, 1 rank)";
  os << "campaign " << plan["name"].get<std::string>() << ": " << plan["beds"].size() << " beds, "
     << plan["runs"].size() << " runs, " << plan["ranks"].get<int>() << " rank(s) each, in " << dir.string()
     << "\n";
  std::map<std::string, std::pair<double, ConfigFigures>> beds;
  for (const auto& b : plan["beds"]) {
    const std::string id = b["id"];
    const ConfigFigures f =
        config_figures((std::stringstream() << std::ifstream(task_paths(dir, id).config).rdbuf()).str());
    bool m = false;
    const double n = bed_grains(dir, id, f, m);
    beds[id] = {n, f};
    char line[160];
    std::snprintf(line, sizeof line, "  %-6s %-14s %8.0f grains%-7s  ", id.c_str(),
                  b["parent"].is_null() ? "pour" : ("resettle " + b["parent"].get<std::string>()).c_str(), n,
                  m ? "" : " (est.)");
    os << line << values_text(b["assignments"]) << "\n";
  }
  double total_ps = 0, total_disk = 0;
  for (const auto& run : plan["runs"]) {
    const std::string id = run["id"];
    const ConfigFigures f =
        config_figures((std::stringstream() << std::ifstream(task_paths(dir, id).config).rdbuf()).str());
    const auto& [grains, bf] = beds[run["bed"].get<std::string>()];
    const double R = bf.radius;
    const double steps =
        impact_steps(f.steps, f.max_time, f.dt, bf.size_R[0] * R, bf.size_R[2] * R, f.v0, f.g);
    const double ps = grains * steps;
    const int checkpoints = f.checkpoint_every ? f.checkpoint_keep : 1;  // else only the final one
    const double disk = run_disk_bytes(grains, checkpoints, f.dump_every ? steps / f.dump_every : 0);
    total_ps += ps;
    total_disk += disk;
    char line[200];
    std::snprintf(line, sizeof line, "  %-6s on %-5s %9.3g steps %9.3g particle-steps %8.3g core-h %9s  ",
                  id.c_str(), run["bed"].get<std::string>().c_str(), steps, ps, core_hours(ps, r),
                  human_bytes(disk).c_str());
    os << line << values_text(run["assignments"]) << "\n";
  }
  char line[300];
  std::snprintf(
      line, sizeof line,
      "total: %.3g particle-steps in the runs, %.3g core-hours at %.3g M particle-steps/s per core (%s), "
      "%s on disk (beds not counted: their steps are known once made)\n",
      total_ps, core_hours(total_ps, r), r / 1e6, source, human_bytes(total_disk).c_str());
  os << line;
}

}  // namespace sid
