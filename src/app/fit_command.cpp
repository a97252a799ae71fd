#include "app/fit_command.h"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <set>
#include <sstream>

#include "app/serial_errors.h"
#include "campaign/fit_scaling.h"
#include "campaign/fit_sweeps.h"
#include "io/config.h"

namespace sid {

namespace {

constexpr const char* kR2Definition =
    "r2_correlation: the squared Pearson correlation of F_sim with the fitted C_1 F_m,3D (the paper's \"r^2 "
    "correlation coefficient of the fit\"; C_1 cancels); r2_determination: 1 - sum (F_sim - C_1 F_m,3D)^2 / "
    "sum (F_sim - mean F_sim)^2 of the same fit";

std::optional<double> number(const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::string value_of(const RunPoint& p, const std::string& key) {
  for (const Assignment& a : p)
    if (a.key == key) return a.value;
  return "";
}

nlohmann::json opt(const std::optional<double>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json();
}

// A parameter of the table: its value in the table's unit, or "varied" when it changes within the sweep.
nlohmann::json cell(const std::vector<const FitRunData*>& runs, double FitRunData::*field, double unit) {
  if (runs.empty()) return nullptr;
  double lo = runs[0]->*field, hi = lo;
  for (const FitRunData* r : runs) lo = std::min(lo, r->*field), hi = std::max(hi, r->*field);
  if (hi > lo * (1 + 1e-9)) return "varied";
  return lo / unit;
}

// phi0: the beds' preset as the paper's letter (C, M, L) and the measured range.
nlohmann::json phi0_cell(const std::vector<const FitRunData*>& runs) {
  std::set<std::string> presets;
  std::optional<double> lo, hi;
  for (const FitRunData* r : runs) {
    if (!r->preset.empty()) presets.insert(r->preset);
    if (r->phi0)
      lo = std::min(lo.value_or(*r->phi0), *r->phi0), hi = std::max(hi.value_or(*r->phi0), *r->phi0);
  }
  std::string letter = presets.size() > 1 ? "varied" : "";
  if (presets.size() == 1) {
    const std::string& p = *presets.begin();
    letter = p == "compact" ? "C" : p == "medium" ? "M" : p == "loose" ? "L" : p;
  }
  return {{"preset", letter}, {"measured", lo ? nlohmann::json{*lo, *hi} : nlohmann::json()}};
}

nlohmann::json power_law_json(const std::optional<PowerLawFit>& f) {
  if (!f) return nullptr;
  return {{"exponent", f->exponent},
          {"prefactor", f->prefactor},
          {"stderr", opt(f->stderr_exponent)},
          {"ci", f->ci_low ? nlohmann::json{*f->ci_low, *f->ci_high} : nlohmann::json()},
          {"note", f->note}};
}

nlohmann::json fit_json(const ScalingFit& s) {
  return {{"C1", s.c1},
          {"C1_ci", s.c1_ci_low ? nlohmann::json{*s.c1_ci_low, *s.c1_ci_high} : nlohmann::json()},
          {"r2_correlation", opt(s.r2_correlation)},
          {"r2_determination", opt(s.r2_determination)},
          {"r2_note", s.r2_note},
          {"exponent", power_law_json(s.measured)},
          {"expected_exponent", s.expected ? nlohmann::json(s.expected->exponent) : nlohmann::json()},
          {"exponent_note", s.exponent_note}};
}

nlohmann::json sweep_json(const FitInputs& in, const SweepGroup& g) {
  std::vector<const FitRunData*> used;
  nlohmann::json left = nlohmann::json::array(), points = nlohmann::json::array();
  std::vector<double> fs, fm, x;
  bool numeric = true;
  for (int i : g.runs) {
    const FitRunData& r = in.runs[i];
    if (!r.left_out.empty()) {
      left.push_back({{"run", r.id}, {"reason", r.left_out}});
      continue;
    }
    used.push_back(&r);
    const std::optional<double> v = number(value_of(r.point, g.key));
    numeric = numeric && v.has_value();
    fs.push_back(r.f_sim), fm.push_back(r.f_model), x.push_back(v.value_or(0));
  }
  nlohmann::json fixed = nlohmann::json::object();
  for (const Assignment& a : g.fixed) fixed[a.key] = a.value;
  nlohmann::json j = {{"label", sweep_label(g)},
                      {"key", g.key},
                      {"covaried", g.covaried},
                      {"fixed", fixed},
                      {"block", g.block},
                      {"n", used.size()},
                      {"left_out", left},
                      {"E_MPa", cell(used, &FitRunData::youngs_modulus, 1e6)},
                      {"rho_g_per_cc", cell(used, &FitRunData::density, 1e3)},
                      {"R_mm", cell(used, &FitRunData::radius, 1e-3)},
                      {"v0_m_per_s", cell(used, &FitRunData::v0, 1.0)},
                      {"phi0", phi0_cell(used)}};
  try {
    const ScalingFit s = fit_sweep(fs, fm, numeric ? std::span<const double>(x) : std::span<const double>());
    j["fit"] = fit_json(s);
    for (std::size_t k = 0; k < used.size(); ++k)
      points.push_back({{"run", used[k]->id},
                        {"value", value_of(used[k]->point, g.key)},
                        {"x", numeric ? nlohmann::json(x[k]) : nlohmann::json()},
                        {"F_sim_N", used[k]->f_sim},
                        {"F_sd_N", used[k]->f_sd},
                        {"F_m3d_C1_1_N", used[k]->f_model},
                        {"F_fit_N", s.c1 * used[k]->f_model}});
  } catch (const FitError& e) {
    j["fit"] = nullptr, j["error"] = e.what();
  }
  j["points"] = points;
  return j;
}

}  // namespace

nlohmann::json fit_campaign(const FitInputs& in) {
  std::vector<SweepRun> sr;
  for (const FitRunData& r : in.runs) sr.push_back({r.id, r.block, r.point});
  const std::vector<SweepGroup> groups = group_sweeps(sr);
  nlohmann::json sweeps = nlohmann::json::array(), alone = nlohmann::json::array();
  std::set<int> in_a_sweep;
  for (const SweepGroup& g : groups) {
    sweeps.push_back(sweep_json(in, g));
    in_a_sweep.insert(g.runs.begin(), g.runs.end());
  }
  for (std::size_t i = 0; i < in.runs.size(); ++i)
    if (!in_a_sweep.count(static_cast<int>(i))) alone.push_back(in.runs[i].id);
  return {{"campaign", in.campaign}, {"source", in.source},          {"runs", in.runs.size()},
          {"force", in.force},       {"confidence", kFitConfidence}, {"r2_definition", kR2Definition},
          {"sweeps", sweeps},        {"not_in_a_sweep", alone}};
}

int fit_main(int argc, char** argv) {
  CLI::App app{"sid fit: eq. 11 fitted to a campaign's F_m per sweep (C_1, r^2, power-law exponents)"};
  app.name("sid fit");
  std::string path, format = "text", force = "paper", output;
  app.add_option("campaign", path, "campaign directory, or its results.json (sid campaign collect)")
      ->required()
      ->check(CLI::ExistingPath);
  app.add_option("--format", format, "text (the paper's table), csv or json")
      ->check(CLI::IsMember({"text", "csv", "json"}));
  app.add_option("--force", force,
                 "F_m: the paper's rule (its fits' number, default), or the DSW first-peak force of the "
                 "authors' detector or the smoothed one over the middle half")
      ->check(CLI::IsMember({"paper", "authors", "filtered"}));
  app.add_option("-o,--output", output, "write to this file instead of stdout");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : 2;
  }
  return run_serial_command("sid fit", [&] {
    const FitInputs in = read_fit_inputs(path, force_pick(force));
    const nlohmann::json fit = fit_campaign(in);
    const std::string text = format == "json"  ? fit.dump(2) + "\n"
                             : format == "csv" ? fit_table_csv(fit)
                                               : fit_table_text(fit);
    if (output.empty()) {
      std::cout << text;
    } else {
      std::ofstream(output) << text;
    }
    const bool any = std::any_of(fit["sweeps"].begin(), fit["sweeps"].end(),
                                 [](const nlohmann::json& s) { return s["fit"].is_object(); });
    if (!any) std::cerr << "sid fit: no sweep of " << path << " could be fitted (see the table's notes)\n";
    return any ? 0 : 1;
  });
}

}  // namespace sid
