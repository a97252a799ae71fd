// The goodness-of-fit table of `sid fit` as text (the paper's layout plus the exponent columns) and CSV,
// rendered from fit_campaign's JSON.
#include <cstdio>
#include <sstream>

#include "app/campaign_collect.h"
#include "app/fit_command.h"

namespace sid {

namespace {

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

// A parameter cell: a number (%g) or "varied".
std::string param(const nlohmann::json& c) {
  if (c.is_number()) return fmt("%g", c.get<double>());
  return c.is_string() ? c.get<std::string>() : "?";
}

std::string phi0_text(const nlohmann::json& c) {
  std::string s = c.value("preset", "");
  const nlohmann::json& m = c["measured"];
  if (m.is_array()) {
    const double lo = m[0], hi = m[1];
    if (!s.empty()) s += " ";
    s += fmt("%.3f", lo);
    if (hi - lo > 5e-4) s += fmt("-%.3f", hi);
  }
  return s.empty() ? "?" : s;
}

std::string num(const nlohmann::json& v, const char* f, double scale = 1.0) {
  return v.is_number() ? fmt(f, v.get<double>() * scale) : "";
}

std::string interval(const nlohmann::json& ci, const char* f, double scale = 1.0) {
  if (!ci.is_array()) return "";
  std::string s(1, '[');  // appended piecewise: GCC 12 warns (-Wrestrict) on "[" + std::string temporaries
  s += fmt(f, ci[0].get<double>() * scale);
  s += ", ";
  s += fmt(f, ci[1].get<double>() * scale);
  s += ']';
  return s;
}

std::string left_out_text(const nlohmann::json& left) {
  std::string s;
  for (const auto& l : left)
    s += (s.empty() ? "" : "; ") + l["run"].get<std::string>() + ": " + l["reason"].get<std::string>();
  return s;
}

}  // namespace

std::string fit_table_text(const nlohmann::json& fit) {
  std::ostringstream os;
  os << "sid fit: campaign " << fit["campaign"].get<std::string>() << ", " << fit["runs"].get<int>()
     << " runs; F_sim = " << fit["force"].get<std::string>() << "; C_1 = argmin sum (F_sim - C_1 F_m,3D)^2\n";
  char line[400];
  std::snprintf(line, sizeof line, "%8s %9s %7s %8s %-11s | %-21s | %7s %7s | %3s | %-22s %8s | %s\n",
                "E (MPa)", "rho (g/cc)", "R (mm)", "v0 (m/s)", "phi0", "C_1 x1e3 [95 % CI]", "r^2 (%)",
                "R^2 (%)", "n", "exponent [95 % CI]", "expected", "sweep");
  os << line;
  for (const auto& s : fit["sweeps"]) {
    const nlohmann::json& f = s["fit"];
    std::string c1 = "-", r2 = "-", det = "-", ex = "-", expd = "-";
    if (f.is_object()) {
      c1 = num(f["C1"], "%.3g", 1e3) + " " + interval(f["C1_ci"], "%.3g", 1e3);
      r2 = f["r2_correlation"].is_number() ? num(f["r2_correlation"], "%.1f", 100) : "n/a";
      det = f["r2_determination"].is_number() ? num(f["r2_determination"], "%.1f", 100) : "n/a";
      if (f["exponent"].is_object())
        ex = num(f["exponent"]["exponent"], "%.3f") + " " + interval(f["exponent"]["ci"], "%.2f");
      expd = num(f["expected_exponent"], "%.3f");
    }
    std::snprintf(line, sizeof line, "%8s %9s %7s %8s %-11s | %-21s | %7s %7s | %3d | %-22s %8s | %s\n",
                  param(s["E_MPa"]).c_str(), param(s["rho_g_per_cc"]).c_str(), param(s["R_mm"]).c_str(),
                  param(s["v0_m_per_s"]).c_str(), phi0_text(s["phi0"]).c_str(), c1.c_str(), r2.c_str(),
                  det.c_str(), s["n"].get<int>(), ex.c_str(), expd.c_str(),
                  s["label"].get<std::string>().c_str());
    os << line;
  }
  for (const auto& s : fit["sweeps"]) {
    const std::string label = s["label"];
    if (s.contains("error")) os << "  " << label << ": not fitted: " << s["error"].get<std::string>() << "\n";
    if (!s["left_out"].empty()) os << "  " << label << ": left out: " << left_out_text(s["left_out"]) << "\n";
    const nlohmann::json& f = s["fit"];
    if (!f.is_object()) continue;
    for (const char* note : {"r2_note", "exponent_note"})
      if (!f[note].get<std::string>().empty())
        os << "  " << label << ": " << f[note].get<std::string>() << "\n";
    if (f["exponent"].is_object() && !f["exponent"]["note"].get<std::string>().empty())
      os << "  " << label << ": exponent: " << f["exponent"]["note"].get<std::string>() << "\n";
  }
  if (fit["sweeps"].empty()) os << "  no sweep: no two runs differ in one swept key\n";
  if (!fit["not_in_a_sweep"].empty()) os << "  runs in no sweep: " << fit["not_in_a_sweep"].dump() << "\n";
  os << "  " << fit["r2_definition"].get<std::string>()
     << "; intervals: t distribution (C_1: n - 1, exponent: n - 2 "
     << "degrees of freedom); expected: the log-log slope of eq. 11 over the same runs\n";
  return os.str();
}

std::string fit_table_csv(const nlohmann::json& fit) {
  std::ostringstream os;
  os << "sweep,key,block,E_MPa,rho_g_per_cc,R_mm,v0_m_per_s,phi0_preset,phi0_low,phi0_high,n,C1_x1e3,"
        "C1_ci_low_x1e3,C1_ci_high_x1e3,r2_correlation_percent,r2_determination_percent,exponent,"
        "exponent_ci_low,exponent_ci_high,expected_exponent,left_out,error\n";
  for (const auto& s : fit["sweeps"]) {
    const nlohmann::json& f = s["fit"];
    const nlohmann::json none;
    const nlohmann::json& ex = f.is_object() ? f["exponent"] : none;
    const nlohmann::json& m = s["phi0"]["measured"];
    const auto at = [](const nlohmann::json& a, int k) { return a.is_array() ? a[k] : nlohmann::json(); };
    const std::vector<std::string> cells = {s["label"],
                                            s["key"],
                                            std::to_string(s["block"].get<int>()),
                                            param(s["E_MPa"]),
                                            param(s["rho_g_per_cc"]),
                                            param(s["R_mm"]),
                                            param(s["v0_m_per_s"]),
                                            s["phi0"]["preset"],
                                            num(at(m, 0), "%.6g"),
                                            num(at(m, 1), "%.6g"),
                                            std::to_string(s["n"].get<int>()),
                                            f.is_object() ? num(f["C1"], "%.6g", 1e3) : "",
                                            f.is_object() ? num(at(f["C1_ci"], 0), "%.6g", 1e3) : "",
                                            f.is_object() ? num(at(f["C1_ci"], 1), "%.6g", 1e3) : "",
                                            f.is_object() ? num(f["r2_correlation"], "%.6g", 100) : "",
                                            f.is_object() ? num(f["r2_determination"], "%.6g", 100) : "",
                                            ex.is_object() ? num(ex["exponent"], "%.6g") : "",
                                            ex.is_object() ? num(at(ex["ci"], 0), "%.6g") : "",
                                            ex.is_object() ? num(at(ex["ci"], 1), "%.6g") : "",
                                            f.is_object() ? num(f["expected_exponent"], "%.6g") : "",
                                            left_out_text(s["left_out"]),
                                            s.value("error", "")};
    for (std::size_t k = 0; k < cells.size(); ++k) os << (k ? "," : "") << csv_cell(cells[k]);
    os << "\n";
  }
  return os.str();
}

}  // namespace sid
