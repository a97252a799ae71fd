#include "app/predict_command.h"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <variant>
#include <vector>

#include "theory/contact_time.h"
#include "theory/loft_depth.h"
#include "theory/material_relations.h"
#include "theory/paper_tables.h"
#include "theory/parameters.h"
#include "theory/predictions.h"
#include "theory/sound_speed.h"
#include "theory/wavefront_force.h"

namespace sid {

namespace {

using theory::ParameterInfo;
using theory::Parameters;
using theory::Prediction;
using theory::Solution;
using Json = nlohmann::ordered_json;

struct InputError {
  std::string message;
};

std::string format_number(const char* fmt, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

// strtod that must consume the whole token and give a finite number.
std::optional<double> parse_number(const std::string& text) {
  if (text.empty()) return std::nullopt;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::string known_names() {
  std::string s;
  for (const auto& info : theory::parameter_table()) s += (s.empty() ? "" : " ") + std::string(info.name);
  return s;
}

// Splits NAME=REST and looks NAME up; throws InputError naming the option on failure.
std::pair<const ParameterInfo*, std::string> split_assignment(const std::string& arg, const char* option) {
  const auto eq = arg.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError{std::string(option) + " expects NAME=VALUE, got '" + arg + "'"};
  const std::string name = arg.substr(0, eq);
  const ParameterInfo* info = theory::find_parameter(name);
  if (!info)
    throw InputError{"unknown parameter '" + name + "' in " + option + " (known: " + known_names() + ")"};
  return {info, arg.substr(eq + 1)};
}

double parse_value(const ParameterInfo& info, const std::string& text, const char* option) {
  const auto v = parse_number(text);
  if (!v)
    throw InputError{"parameter " + std::string(info.name) + ": '" + text + "' in " + option +
                     " is not a finite number"};
  return *v;
}

void set_cli_value(Parameters& p, const ParameterInfo& info, double cli_value) {
  p.*info.member = cli_value * info.cli_to_si;
}

struct Sweep {
  const ParameterInfo* info;
  std::vector<double> values;  // command-line units
};

std::vector<Sweep> parse_sweeps(const std::vector<std::string>& args, const std::vector<std::string>& sets) {
  std::vector<Sweep> sweeps;
  for (const auto& arg : args) {
    auto [info, rest] = split_assignment(arg, "--sweep");
    for (const auto& s : sweeps)
      if (s.info == info) throw InputError{"parameter " + std::string(info->name) + " is swept twice"};
    for (const auto& set : sets)
      if (set.substr(0, set.find('=')) == info->name)
        throw InputError{"parameter " + std::string(info->name) + " is given both in --set and in --sweep"};
    Sweep sw{info, {}};
    std::stringstream ss(rest);
    std::string item;
    while (std::getline(ss, item, ',')) sw.values.push_back(parse_value(*info, item, "--sweep"));
    if (sw.values.empty() || rest.back() == ',')
      throw InputError{"parameter " + std::string(info->name) + ": --sweep needs a list v1,v2,..."};
    sweeps.push_back(std::move(sw));
  }
  return sweeps;
}

void check_valid(const Parameters& p) {
  const auto errors = theory::validate(p);
  if (errors.empty()) return;
  std::string msg;
  for (const auto& e : errors) msg += (msg.empty() ? "" : "; ") + e;
  throw InputError{msg};
}

// ---- the reported quantities, in one list that drives every format ----

enum class Hint { kNone, kDepth, kRadius, kLength };

struct Field {
  const char* section;
  const char* key;
  const char* unit;
  const char* meaning;
  std::function<std::optional<double>(const Prediction&)> get;
  Hint hint = Hint::kNone;
  const Solution* (*solution)(const Prediction&) = nullptr;  // for the reason when there is no value
};

std::optional<double> value_of(const Solution& s) {
  return s.value;
}

#define SID_SCALAR(member) [](const Prediction& p) -> std::optional<double> { return p.member; }
#define SID_SOLUTION(member)                                                                     \
  [](const Prediction& p) -> std::optional<double> { return value_of(p.member); }, Hint::kDepth, \
      [](const Prediction& p) -> const Solution* { return &p.member; }
#define SID_RADIUS(member)                                                                        \
  [](const Prediction& p) -> std::optional<double> { return value_of(p.member); }, Hint::kRadius, \
      [](const Prediction& p) -> const Solution* { return &p.member; }

const std::vector<Field>& fields() {
  static const std::vector<Field> kFields = {
      {"grain and contact", "mass", "kg", "particle mass (4/3) pi R^3 rho", SID_SCALAR(mass)},
      {"grain and contact", "E_eq", "Pa", "E* = E / (2 (1 - nu^2))", SID_SCALAR(E_eq)},
      {"grain and contact", "R_eff", "m", "R* = R / 2", SID_SCALAR(R_eff)},
      {"grain and contact", "k_hertz", "N/m^1.5", "k = (4/3) E* sqrt(R*)", SID_SCALAR(k_hertz)},
      {"grain and contact", "c_m", "m/s", "material sound speed, eq. 7", SID_SCALAR(c_m)},
      {"grain and contact", "L_e", "m/s", "elastic limit 2e-4 c_m (inferred from the paper's tables)",
       SID_SCALAR(L_e)},
      {"grain and contact", "tau_c", "s", "Hertz contact time at V = v0, eq. 8 (prefactor 2.94)",
       SID_SCALAR(tau_c)},
      {"grain and contact", "tau_c_hertz", "s", "same with the exact Hertz constant 2.94328",
       SID_SCALAR(tau_c_hertz)},
      {"grain and contact", "dt_max", "s", "the paper's time-step bound, 1 % of tau_c", SID_SCALAR(dt_max)},
      {"bed at rest (eqs. 3-5)", "channel_depth", "m", "depth the averages use, 160 R",
       SID_SCALAR(channel_depth), Hint::kDepth},
      {"bed at rest (eqs. 3-5)", "delta0_floor", "m", "initial overlap at 160 R, eq. 4",
       SID_SCALAR(delta0_floor), Hint::kLength},
      {"bed at rest (eqs. 3-5)", "delta0_floor_cohesive", "m", "same, solved with SJKR cohesion",
       SID_SCALAR(delta0_floor_cohesive), Hint::kLength},
      {"bed at rest (eqs. 3-5)", "c0_floor", "m/s", "bulk sound speed at 160 R, eq. 5", SID_SCALAR(c0_floor)},
      {"bed at rest (eqs. 3-5)", "c0_mean", "m/s",
       "c0 averaged over depth 0..160 R (paper: x1.0575, see docs)", SID_SCALAR(c0_mean)},
      {"wavefront (eqs. 10-11)", "F_p_1d", "N", "Pal's 1-D peak force, eq. 10", SID_SCALAR(F_p_1d)},
      {"wavefront (eqs. 10-11)", "F_m3d", "N", "3-D wavefront force C_1 k (5 m v0^2 / 4k)^{3/5}, eq. 11",
       SID_SCALAR(F_m3d)},
      {"wavefront (eqs. 10-11)", "delta_m", "m", "wavefront overlap (F_m / k)^{2/3}", SID_SCALAR(delta_m),
       Hint::kLength},
      {"wavefront (eqs. 10-11)", "F_c_m", "N", "cohesive force at delta_m, k_c A_c(delta_m)",
       SID_SCALAR(F_c_m)},
      {"loft balance (eq. 12)", "z_LD", "m", "loft depth", SID_SOLUTION(z_LD)},
      {"loft balance (eq. 12)", "z_LD_low", "m", "loft depth with C_1 - sigma", SID_SOLUTION(z_LD_low)},
      {"loft balance (eq. 12)", "z_LD_high", "m", "loft depth with C_1 + sigma", SID_SOLUTION(z_LD_high)},
      {"loft balance (eq. 12)", "R_c", "m", "critical radius (z_LD = 0)", SID_RADIUS(R_c)},
      {"loft balance (eq. 12)", "R_c_low", "m", "critical radius with C_1 - sigma", SID_RADIUS(R_c_low)},
      {"loft balance (eq. 12)", "R_c_high", "m", "critical radius with C_1 + sigma", SID_RADIUS(R_c_high)},
      {"loft balance (eq. 12)", "z_LD_no_self_weight", "m",
       "without the (4/3) pi R^3 term (the paper's g rows)", SID_SOLUTION(z_LD_no_self_weight)},
      {"loft balance (eq. 12)", "R_c_no_cohesion", "m", "without cohesion (the paper's R_c column)",
       SID_RADIUS(R_c_no_cohesion)},
  };
  return kFields;
}

#undef SID_SCALAR
#undef SID_SOLUTION
#undef SID_RADIUS

// "2.42 cm = 19.4 R" and the like, so a reader need not convert.
std::string readable(const Field& f, double v, double radius) {
  switch (f.hint) {
    case Hint::kDepth:
      return format_number("%.3g cm", v * 100) + " = " + format_number("%.3g R", v / radius);
    case Hint::kRadius:
      return format_number("%.3g mm", v * 1e3);
    case Hint::kLength:
      return format_number("%.4g um", v * 1e6) + " = " + format_number("%.3g R", v / radius);
    case Hint::kNone:
      break;
  }
  return "";
}

// ---- single parameter set ----

Json inputs_json(const Parameters& p) {
  Json in;
  for (const auto& info : theory::parameter_table()) in[std::string(info.name)] = theory::cli_value(p, info);
  return in;
}

Json optional_json(const std::optional<double>& v) {
  return v ? Json(*v) : Json(nullptr);
}

Json prediction_json(const Prediction& pr) {
  Json j;
  j["units"] = "SI; inputs.wavefront_angle in degrees; depths in m below the free surface";
  j["inputs"] = inputs_json(pr.inputs);
  Json notes = Json::array();
  for (const auto& f : fields()) {
    const std::string key = f.key;
    if (key.ends_with("_low") || key.ends_with("_high")) continue;  // reported as *_range below
    j[key] = optional_json(f.get(pr));
    if (key == "z_LD")
      j["z_LD_range"] = {optional_json(pr.z_LD_low.value), optional_json(pr.z_LD_high.value)};
    if (key == "R_c") j["R_c_range"] = {optional_json(pr.R_c_low.value), optional_json(pr.R_c_high.value)};
  }
  for (const auto& f : fields())
    if (f.solution && !f.solution(pr)->value)
      notes.push_back(std::string(f.key) + ": " + f.solution(pr)->reason);
  for (const auto& w : pr.warnings) notes.push_back("warning: " + w);
  j["notes"] = notes;
  return j;
}

void print_prediction_text(const Prediction& pr, std::ostream& os) {
  os << "sid predict: closed-form predictions of Frizzell & Hartzell (2024), SI units\n";
  os << "(depths in m below the free surface; z/R where noted; C_1 sigma = "
     << theory::kScalingCoefficientSigma << ")\n\ninputs\n";
  for (const auto& info : theory::parameter_table()) {
    char line[200];
    std::snprintf(line, sizeof line, "  %-24s %14.7g %-8s %-6s %s\n", std::string(info.name).c_str(),
                  theory::cli_value(pr.inputs, info), std::string(info.cli_unit).c_str(),
                  std::string(info.symbol).c_str(), std::string(info.meaning).c_str());
    os << line;
  }
  std::string section;
  std::vector<std::string> reasons;
  for (const auto& f : fields()) {
    if (section != f.section) {
      section = f.section;
      os << "\n" << section << "\n";
    }
    const auto v = f.get(pr);
    char line[240];
    if (v) {
      const std::string extra = readable(f, *v, pr.inputs.radius);
      std::snprintf(line, sizeof line, "  %-24s %14.7g %-8s %s%s%s\n", f.key, *v, f.unit, f.meaning,
                    extra.empty() ? "" : "  [", extra.empty() ? "" : (extra + "]").c_str());
    } else {
      std::snprintf(line, sizeof line, "  %-24s %14s %-8s %s\n", f.key, "none", f.unit, f.meaning);
      reasons.push_back(std::string(f.key) + ": " + f.solution(pr)->reason);
    }
    os << line;
  }
  if (!reasons.empty()) {
    os << "\nwhy some values are missing\n";
    for (const auto& r : reasons) os << "  " << r << "\n";
  }
  for (const auto& w : pr.warnings) os << "\nwarning: " << w << "\n";
  os << "\nsummary: z_LD = "
     << (pr.z_LD.value ? format_number("%.3g cm", *pr.z_LD.value * 100) + " (" +
                             format_number("%.3g R", *pr.z_LD.value / pr.inputs.radius) + ")"
                       : std::string("none"))
     << ", R_c = " << (pr.R_c.value ? format_number("%.3g mm", *pr.R_c.value * 1e3) : std::string("none"))
     << "\n";
}

// ---- tables (sweeps, paper tables) ----

using Cell = std::variant<std::monostate, double, std::string>;

struct Column {
  std::string key;   // csv / json name
  std::string unit;  // shown in the text header
  const char* fmt;   // printf format for text output
};

struct Table {
  std::string title;
  std::vector<Column> columns;
  std::vector<std::vector<Cell>> rows;
  std::vector<std::string> notes;
};

Cell cell(const std::optional<double>& v) {
  return v ? Cell(*v) : Cell(std::monostate{});
}

std::string text_cell(const Cell& c, const char* fmt) {
  if (std::holds_alternative<double>(c)) return format_number(fmt, std::get<double>(c));
  if (std::holds_alternative<std::string>(c)) return std::get<std::string>(c);
  return "-";
}

std::string csv_cell(const Cell& c) {
  if (std::holds_alternative<double>(c)) return format_number("%.10g", std::get<double>(c));
  if (std::holds_alternative<std::string>(c)) {
    std::string s = std::get<std::string>(c), q = "\"";
    for (char ch : s) q += (ch == '"') ? std::string("\"\"") : std::string(1, ch);
    return q + "\"";
  }
  return "";
}

void print_table_text(const Table& t, std::ostream& os) {
  if (!t.title.empty()) os << t.title << "\n";
  std::vector<std::string> head;
  std::vector<std::size_t> width;
  for (const auto& c : t.columns) {
    head.push_back(c.unit.empty() ? c.key : c.key + " [" + c.unit + "]");
    width.push_back(head.back().size());
  }
  std::vector<std::vector<std::string>> body;
  for (const auto& row : t.rows) {
    body.emplace_back();
    for (std::size_t i = 0; i < row.size(); ++i) {
      body.back().push_back(text_cell(row[i], t.columns[i].fmt));
      width[i] = std::max(width[i], body.back().back().size());
    }
  }
  const auto emit = [&](const std::vector<std::string>& cells) {
    std::string line;
    for (std::size_t i = 0; i < cells.size(); ++i) {
      const bool last = i + 1 == cells.size();
      std::string c = cells[i];
      if (!last) c.append(width[i] - c.size(), ' ');
      line += (i ? "  " : "") + c;
    }
    os << line << "\n";
  };
  emit(head);
  for (const auto& r : body) emit(r);
  for (const auto& n : t.notes) os << "note: " << n << "\n";
}

void print_table_csv(const Table& t, std::ostream& os) {
  for (std::size_t i = 0; i < t.columns.size(); ++i) os << (i ? "," : "") << t.columns[i].key;
  os << "\n";
  for (const auto& row : t.rows) {
    for (std::size_t i = 0; i < row.size(); ++i) os << (i ? "," : "") << csv_cell(row[i]);
    os << "\n";
  }
}

Json table_json(const Table& t) {
  Json j;
  j["title"] = t.title;
  Json units;
  for (const auto& c : t.columns) units[c.key] = c.unit;
  j["units"] = units;
  Json rows = Json::array();
  for (const auto& row : t.rows) {
    Json r;
    for (std::size_t i = 0; i < row.size(); ++i) {
      const Cell& c = row[i];
      if (std::holds_alternative<double>(c))
        r[t.columns[i].key] = std::get<double>(c);
      else if (std::holds_alternative<std::string>(c))
        r[t.columns[i].key] = std::get<std::string>(c);
      else
        r[t.columns[i].key] = nullptr;
    }
    rows.push_back(r);
  }
  j["rows"] = rows;
  j["notes"] = t.notes;
  return j;
}

void print_table(const Table& t, const std::string& format, std::ostream& os) {
  if (format == "json")
    os << table_json(t).dump(2) << "\n";
  else if (format == "csv")
    print_table_csv(t, os);
  else
    print_table_text(t, os);
}

// Every input and every output, one row per prediction: the csv form of single sets and sweeps.
Table full_table(const std::vector<Prediction>& preds) {
  Table t;
  for (const auto& info : theory::parameter_table())
    t.columns.push_back({std::string(info.name), std::string(info.cli_unit), "%.6g"});
  for (const auto& f : fields()) t.columns.push_back({f.key, f.unit, "%.6g"});
  for (const auto& pr : preds) {
    std::vector<Cell> row;
    for (const auto& info : theory::parameter_table()) row.push_back(theory::cli_value(pr.inputs, info));
    for (const auto& f : fields()) row.push_back(cell(f.get(pr)));
    t.rows.push_back(std::move(row));
  }
  return t;
}

// The swept inputs and the headline outputs: the text form of a sweep.
Table sweep_table(const std::vector<Prediction>& preds, const std::vector<Sweep>& sweeps) {
  Table t;
  t.title = "sid predict sweep (SI units; depths in m below the surface; '-' = no solution, see notes)";
  for (const auto& s : sweeps)
    t.columns.push_back({std::string(s.info->name), std::string(s.info->cli_unit), "%.6g"});
  const std::vector<std::string> keys = {"c_m", "tau_c", "c0_mean", "F_m3d", "delta_m", "z_LD", "R_c"};
  for (const auto& k : keys)
    for (const auto& f : fields())
      if (k == f.key) t.columns.push_back({f.key, f.unit, "%.6g"});
  for (const auto& pr : preds) {
    std::vector<Cell> row;
    for (const auto& s : sweeps) row.push_back(theory::cli_value(pr.inputs, *s.info));
    for (const auto& k : keys)
      for (const auto& f : fields())
        if (k == f.key) {
          row.push_back(cell(f.get(pr)));
          if (f.solution && !f.solution(pr)->value) {
            const std::string note = std::string(f.key) + ": " + f.solution(pr)->reason;
            if (std::find(t.notes.begin(), t.notes.end(), note) == t.notes.end()) t.notes.push_back(note);
          }
        }
    for (const auto& w : pr.warnings)
      if (std::find(t.notes.begin(), t.notes.end(), "warning: " + w) == t.notes.end())
        t.notes.push_back("warning: " + w);
    t.rows.push_back(std::move(row));
  }
  return t;
}

// ---- the paper's tables, recomputed ----

// Does v, rounded to the printed decimals, equal the printed number?
bool rounds_to(double v, double printed, int decimals) {
  const double scale = std::pow(10.0, decimals);
  return std::abs(v * scale - printed * scale) <= 0.5 + 1e-9;
}

Table loft_depth_paper_table() {
  Table t;
  t.title = "Table 'loft depth' recomputed (eq. 12; v0 = 10 m/s, phi = 0.62, theta = 1 deg, base otherwise)";
  t.columns = {{"case", "", "%s"},
               {"z_LD", "cm", "%.3f"},
               {"z_LD_no_self_weight", "cm", "%.3f"},
               {"z_LD_printed", "cm", "%.2f"},
               {"z_LD_reproduced_by", "", "%s"},
               {"R_c", "mm", "%.2f"},
               {"R_c_no_cohesion", "mm", "%.2f"},
               {"R_c_printed", "mm", "%.1f"},
               {"R_c_reproduced_by", "", "%s"}};
  for (const auto& row : theory::paper_loft_depth_table()) {
    Parameters p;
    set_cli_value(p, *theory::find_parameter(row.parameter), row.value);
    const Prediction pr = theory::predict(p);
    const auto cm = [](const Solution& s) {
      return s.value ? std::optional<double>(*s.value * 100) : std::nullopt;
    };
    const auto mm = [](const Solution& s) {
      return s.value ? std::optional<double>(*s.value * 1e3) : std::nullopt;
    };
    const auto z = cm(pr.z_LD), z_nw = cm(pr.z_LD_no_self_weight);
    const auto r = mm(pr.R_c), r_nc = mm(pr.R_c_no_cohesion);
    std::string z_by = "n/a", r_by = "n/a";
    if (row.z_LD_cm) {
      z_by = (z && rounds_to(*z, *row.z_LD_cm, 2)) ? "eq. 12" : "";
      if (z_nw && rounds_to(*z_nw, *row.z_LD_cm, 2))
        z_by += z_by.empty() ? "no self-weight" : ", no self-weight";
      if (z_by.empty()) z_by = "none";
    } else if (!z) {
      z_by = "both n/a";
    }
    if (row.R_c_mm) {
      r_by = (r && rounds_to(*r, *row.R_c_mm, 1)) ? "eq. 12" : "";
      if (r_nc && rounds_to(*r_nc, *row.R_c_mm, 1)) r_by += r_by.empty() ? "no cohesion" : ", no cohesion";
      if (r_by.empty()) r_by = "none";
    } else if (!r) {
      r_by = "both n/a";
    }
    t.rows.push_back({std::string(row.label), cell(z), cell(z_nw), cell(row.z_LD_cm), z_by, cell(r),
                      cell(r_nc), cell(row.R_c_mm), r_by});
  }
  t.notes = {
      "the g rows drop the grain's self-weight (4/3) pi R^3 rho g; the other rows keep it (PHYSICS.md D9)",
      "the printed R_c column is eq. 12 at z = 0 without the cohesion term, for every row",
      "sid's default (z_LD, R_c) is eq. 12 as printed; the other columns are the paper's conventions"};
  return t;
}

Table timestep_paper_table() {
  Table t;
  t.title = "Tables 'E_dt_check', 'rho_dt_check', 'particle_size_timestep' recomputed (eq. 7, eq. 8, L_e)";
  t.columns = {{"table", "", "%s"},
               {"E", "Pa", "%.3g"},
               {"rho", "kg/m^3", "%.4g"},
               {"R", "m", "%.4g"},
               {"v0", "m/s", "%.5g"},
               {"dt", "s", "%.0e"},
               {"c_m", "m/s", "%.2f"},
               {"c_m_printed", "m/s", "%.1f"},
               {"tau_c", "s", "%.4e"},
               {"tau_c_printed", "s", "%.3e"},
               {"tau_c_hertz", "s", "%.4e"},
               {"dt_over_tau_c", "%", "%.3f"},
               {"dt_over_tau_c_printed", "%", "%.3g"},
               {"L_e", "mm/s", "%.3f"},
               {"L_e_printed", "mm/s", "%.4g"},
               {"note", "", "%s"}};
  for (const auto& row : theory::paper_timestep_table()) {
    Parameters p;
    p.youngs_modulus = row.youngs_modulus;
    p.density = row.density;
    p.radius = row.radius;
    p.piston_velocity = row.piston_velocity;
    const Prediction pr = theory::predict(p);
    t.rows.push_back({std::string(row.table), row.youngs_modulus, row.density, row.radius,
                      row.piston_velocity, row.dt, pr.c_m, cell(row.c_m), pr.tau_c, row.tau_c, pr.tau_c_hertz,
                      100 * row.dt / pr.tau_c, row.dt_percent, pr.L_e * 1e3, cell(row.L_e_mm_s),
                      std::string(row.note)});
  }
  t.notes = {"tau_c is eq. 8 with M = m/2, E_eq = E*, R = R/2, V_in = v0; tau_c_hertz uses C_H = 2.94328",
             "L_e = 2e-4 c_m is inferred: it equals every printed L_e, the paper gives no formula"};
  return t;
}

Table sound_speed_paper_table() {
  Table t;
  t.title = "Table 'validity', column c0, recomputed (eq. 5, continuous average over 0..160 R)";
  t.columns = {{"case", "", "%s"},
               {"phi", "-", "%.2f"},
               {"c0_mean", "m/s", "%.3f"},
               {"c0_printed", "m/s", "%.2f"},
               {"printed_over_sid", "-", "%.4f"},
               {"note", "", "%s"}};
  for (const auto& row : theory::paper_sound_speed_table()) {
    const double c0 = theory::sound_speed_depth_average(row.youngs_modulus, 0.2, row.density, row.radius,
                                                        row.packing_fraction, row.gravity,
                                                        theory::kPaperChannelDepthRadii * row.radius);
    t.rows.push_back(
        {std::string(row.label), row.packing_fraction, c0, row.c0, row.c0 / c0, std::string(row.note)});
  }
  t.notes = {
      "every printed c0 is 1.05753 (+-0.00001) x the continuous average; no depth-sampling rule found "
      "reproduces the factor (docs/theory.md); ratios between cases agree to the printed digits",
      "phi = 0.58 for the medium-filled beds (R sweep, lunar-like), 0.62 for the compact ones"};
  return t;
}

// ---- driver ----

std::vector<Parameters> expand(const Parameters& base, const std::vector<Sweep>& sweeps) {
  std::vector<Parameters> out{base};
  for (const auto& s : sweeps) {
    std::vector<Parameters> next;
    for (const auto& p : out)
      for (double v : s.values) {
        Parameters q = p;
        set_cli_value(q, *s.info, v);
        next.push_back(q);
      }
    out = std::move(next);
  }
  return out;
}

}  // namespace

CLI::App* add_predict_subcommand(CLI::App& app, PredictOptions& opt) {
  CLI::App* cmd = app.add_subcommand(
      "predict", "closed-form predictions of the paper (delta0, c0, c_m, tau_c, L_e, F_m, z_LD, R_c)");
  std::string names;
  for (const auto& info : theory::parameter_table())
    names += "\n    " + std::string(info.name) + " [" + std::string(info.cli_unit) + "]";
  auto* set = cmd->add_option("--set", opt.sets, "NAME=VALUE (repeatable); NAME is one of:" + names);
  auto* sweep = cmd->add_option("--sweep", opt.sweeps,
                                "NAME=v1,v2,... one row per value (repeatable: the product of all lists)");
  cmd->add_option("--format", opt.format, "output format")
      ->check(CLI::IsMember({"table", "json", "csv"}))
      ->capture_default_str();
  cmd->add_option("--paper-table", opt.paper_table, "print one of the paper's tables recomputed")
      ->check(CLI::IsMember({"loft-depth", "timestep", "sound-speed"}))
      ->excludes(set)
      ->excludes(sweep);
  return cmd;
}

int predict_command(const PredictOptions& opt) {
  try {
    if (!opt.paper_table.empty()) {
      const Table t = opt.paper_table == "loft-depth" ? loft_depth_paper_table()
                      : opt.paper_table == "timestep" ? timestep_paper_table()
                                                      : sound_speed_paper_table();
      print_table(t, opt.format, std::cout);
      return 0;
    }
    Parameters base;
    for (const auto& arg : opt.sets) {
      auto [info, text] = split_assignment(arg, "--set");
      set_cli_value(base, *info, parse_value(*info, text, "--set"));
    }
    const std::vector<Sweep> sweeps = parse_sweeps(opt.sweeps, opt.sets);
    const std::vector<Parameters> sets = expand(base, sweeps);
    for (const auto& p : sets) check_valid(p);  // nothing is printed unless every row is valid
    std::vector<Prediction> preds;
    for (const auto& p : sets) preds.push_back(theory::predict(p));

    if (opt.format == "csv") {
      print_table_csv(full_table(preds), std::cout);
    } else if (opt.format == "json") {
      if (sweeps.empty()) {
        std::cout << prediction_json(preds.front()).dump(2) << "\n";
      } else {
        Json j;
        Json names = Json::array();
        for (const auto& s : sweeps) names.push_back(std::string(s.info->name));
        j["sweep"] = names;
        j["results"] = Json::array();
        for (const auto& pr : preds) j["results"].push_back(prediction_json(pr));
        std::cout << j.dump(2) << "\n";
      }
    } else if (sweeps.empty()) {
      print_prediction_text(preds.front(), std::cout);
    } else {
      print_table_text(sweep_table(preds, sweeps), std::cout);
    }
    return 0;
  } catch (const InputError& e) {
    std::cerr << "sid predict: error: " << e.message << "\n";
    return 2;
  }
}

}  // namespace sid
