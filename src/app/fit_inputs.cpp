#include "app/fit_inputs.h"

#include <cmath>
#include <fstream>

#include "app/campaign_layout.h"
#include "io/config.h"
#include "theory/material_relations.h"
#include "theory/wavefront_force.h"

namespace sid {

namespace fs = std::filesystem;

std::string force_key(ForcePick p) {
  if (p == ForcePick::kPaper) return "sensors.paper_wavefront.paper_bed.F_m_N";
  return p == ForcePick::kAuthors ? "sensors.region.F_m_N" : "sensors.region.F_m_filtered_N";
}

ForcePick force_pick(const std::string& name) {
  return name == "paper" ? ForcePick::kPaper : name == "authors" ? ForcePick::kAuthors : ForcePick::kFiltered;
}

namespace {

nlohmann::json read_json(const fs::path& p) {
  std::ifstream in(p);
  if (!in) return nullptr;
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  return j.is_discarded() ? nlohmann::json() : j;
}

// The material of the run: its summary's assessment.inputs, else its config (older summaries).
std::string read_material(FitRunData& r, const nlohmann::json& summary, const fs::path& config) {
  const nlohmann::json in = summary.value("assessment", nlohmann::json()).value("inputs", nlohmann::json());
  if (in.is_object()) {
    r.youngs_modulus = in["youngs_modulus_Pa"], r.poisson_ratio = in["poisson_ratio"];
    r.density = in["density_kg_per_m3"], r.radius = in["radius_m"], r.v0 = in["v0_m_per_s"];
    return "";
  }
  try {
    const RunConfig c = load_config(config.string());
    if (!c.impact) return "its config has no [impact]";
    const Species& s = c.species.front();
    r.youngs_modulus = s.youngs_modulus, r.poisson_ratio = s.poisson_ratio, r.density = s.density;
    r.radius = s.radius, r.v0 = c.impact->v0;
    return "";
  } catch (const std::exception& e) {
    return std::string("its material is unknown (no assessment.inputs, config: ") + e.what() + ")";
  }
}

// The measured force and the model for one run with a summary; the reason when it cannot be fitted.
std::string read_forces(FitRunData& r, const nlohmann::json& s, ForcePick pick, const fs::path& config) {
  const nlohmann::json& sensors = s.value("sensors", nlohmann::json());
  if (pick == ForcePick::kPaper) {  // one number per run (sum / Z); its spread over the rule's columns
    const nlohmann::json& w =
        sensors.value("paper_wavefront", nlohmann::json()).value("paper_bed", nlohmann::json());
    if (!w.is_object() || !w.contains("F_m_N"))
      return "no F_m: its summary has no " + force_key(pick) +
             (w.contains("none_reason") ? " (" + w["none_reason"].get<std::string>() + ")"
                                        : " (an impact run of this sid version with [sensors] has it)");
    const nlohmann::json& cols = w.value("F_m_columns_N", nlohmann::json());
    r.f_sim = w["F_m_N"].get<double>(), r.f_sd = cols.value("sd", 0.0), r.f_sensors = cols.value("n", 0);
  } else {
    const nlohmann::json& region = sensors.value("region", nlohmann::json());
    const std::string name = pick == ForcePick::kAuthors ? "F_m_N" : "F_m_filtered_N";
    if (!region.is_object() || !region.contains(name))
      return "no F_m: its summary has no " + force_key(pick) + " (an impact run with [sensors] has it)";
    const nlohmann::json& f = region[name];
    r.f_sim = f.value("mean", 0.0), r.f_sd = f.value("sd", 0.0), r.f_sensors = f.value("n", 0);
  }
  const nlohmann::json& th = s.value("assessment", nlohmann::json()).value("theory", nlohmann::json());
  if (th.is_object() && th.contains("phi0_used")) r.phi0 = th["phi0_used"].get<double>();
  if (const std::string why = read_material(r, s, config); !why.empty()) return why;
  if (r.f_sensors == 0 || !(r.f_sim > 0) || !std::isfinite(r.f_sim))
    return pick == ForcePick::kPaper ? "no F_m: no sensor of the rule's columns saw a force"
                                     : "no F_m: no sensor of the measurement region saw a wavefront peak";
  const double k = theory::pair_hertz_stiffness(r.youngs_modulus, r.poisson_ratio, r.radius);
  r.f_model = theory::wavefront_force_3d(1.0, k, theory::particle_mass(r.radius, r.density), r.v0);
  if (!(r.f_model > 0) || !std::isfinite(r.f_model))
    return "eq. 11 gives no force for its material and v0 = " + std::to_string(r.v0) + " m/s";
  return "";
}

RunPoint point_of(const nlohmann::json& a) {
  RunPoint p;
  if (a.is_array())  // campaign.json: [key, value] pairs in sweep order
    for (const auto& kv : a) p.push_back({kv[0], kv[1]});
  else if (a.is_object())
    for (const auto& [k, v] : a.items()) p.push_back({k, v.get<std::string>()});
  return p;
}

void fill_run(FitRunData& r, const nlohmann::json& summary, const fs::path& dir, ForcePick pick) {
  if (r.state != "done") {
    r.left_out = "not done (" + r.state + (r.left_out.empty() ? "" : ": " + r.left_out) + ")";
    return;
  }
  if (!summary.is_object()) {
    r.left_out = "done but no summary.json";
    return;
  }
  const TaskPaths t = task_paths(dir, r.id);
  r.left_out = read_forces(r, summary, pick, t.config);
}

// The preset a bed was poured with: a re-settled bed's summary says "resettle", its parent's the preset.
std::string bed_preset(const fs::path& dir, const nlohmann::json& beds, std::string id) {
  for (int depth = 0; depth < 8 && !id.empty(); ++depth) {
    const nlohmann::json bed = read_json(task_paths(dir, id).output / "summary.json");
    const std::string p = bed.is_object() ? bed.value("preset", "") : "";
    if (!p.empty() && p != "resettle") return p;
    std::string parent;
    for (const auto& b : beds)
      if (b.value("id", "") == id && b.value("parent", nlohmann::json()).is_string()) parent = b["parent"];
    id = parent;
  }
  return "";
}

}  // namespace

FitInputs read_fit_inputs(const fs::path& path, ForcePick pick) {
  FitInputs in;
  in.source = path.string();
  in.force = force_key(pick) + (pick == ForcePick::kPaper ? "" : ".mean");  // the paper's rule is one number
  const bool collected = fs::is_regular_file(path);
  in.dir = fs::absolute(collected ? path.parent_path() : path);
  const nlohmann::json plan = collected ? read_json(path) : read_campaign_json(in.dir);
  if (!plan.is_object() || !plan.contains("runs") || !plan["runs"].is_array())
    throw ConfigError(path.string() +
                      ": neither a campaign directory nor a results.json of sid campaign collect");
  in.campaign = plan.value("campaign", plan.value("name", std::string()));
  // The beds' parents (campaign.json; beside a results.json when it is still in its directory).
  const nlohmann::json layout = collected ? read_json(in.dir / "campaign.json") : plan;
  const nlohmann::json beds =
      layout.is_object() ? layout.value("beds", nlohmann::json::array()) : nlohmann::json::array();
  for (const auto& j : plan["runs"]) {
    FitRunData r;
    r.id = j["id"], r.bed = j.value("bed", "");
    r.block = j.value("sweep", nlohmann::json()).is_number() ? j["sweep"].get<int>() : -1;
    r.point = point_of(j["assignments"]);
    nlohmann::json summary;
    if (collected) {
      r.state = j.value("state", "unknown"), summary = j.value("summary", nlohmann::json());
    } else {
      const TaskPaths t = task_paths(in.dir, r.id);
      const TaskView v = view_task(t, nullptr);
      r.state = to_string(v.state), r.left_out = v.note;
      if (t.complete()) summary = read_json(t.output / "summary.json");
    }
    fill_run(r, summary, in.dir, pick);
    if (r.left_out.empty()) r.preset = bed_preset(in.dir, beds, r.bed);
    in.runs.push_back(std::move(r));
  }
  return in;
}

}  // namespace sid
