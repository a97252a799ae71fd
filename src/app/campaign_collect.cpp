#include "app/campaign_collect.h"

#include <cstdio>
#include <fstream>
#include <map>
#include <set>

#include "app/campaign_layout.h"
#include "app/campaign_submit.h"
#include "io/summary.h"

namespace sid {

namespace fs = std::filesystem;

int campaign_status(const fs::path& dir, std::ostream& os) {
  const nlohmann::json plan = read_campaign_json(dir);
  const nlohmann::json queue = slurm_queue();
  std::map<std::string, int> counts;
  int failed = 0;
  for (const std::string& id : task_ids(plan)) {
    const TaskView v = view_task(task_paths(dir, id), queue);
    const std::string s = to_string(v.state);
    ++counts[s];
    failed += v.state == TaskState::kFailed;
    char line[120];
    std::snprintf(line, sizeof line, "%-8s %-9s attempts %d", id.c_str(), s.c_str(),
                  v.record.value("attempts", 0));
    os << line;
    if (const std::string job = v.record.value("slurm_job", ""); !job.empty()) os << "  slurm " << job;
    if (!v.note.empty()) os << "  " << v.note;
    os << "\n";
  }
  os << "total:";
  for (const auto& [s, n] : counts) os << " " << n << " " << s;
  os << "\n";
  return failed;
}

namespace {

// Scalars of a summary under dotted names; lists and the echoed config are left out.
void flatten(const nlohmann::json& j, const std::string& prefix, std::map<std::string, std::string>& out) {
  for (const auto& [k, v] : j.items()) {
    if (prefix.empty() && (k == "config" || k == "phase_seconds")) continue;
    const std::string name = prefix.empty() ? k : prefix + "." + k;
    if (v.is_object())
      flatten(v, name, out);
    else if (v.is_number() || v.is_boolean())
      out[name] = v.dump();
    else if (v.is_string())
      out[name] = v.get<std::string>();
  }
}

}  // namespace

int collect_campaign(const fs::path& dir, std::ostream& os) {
  const nlohmann::json plan = read_campaign_json(dir);
  std::vector<std::string> swept;  // in first-seen order
  std::set<std::string> result_names;
  std::vector<std::map<std::string, std::string>> rows;
  nlohmann::json runs = nlohmann::json::array();
  int with_results = 0;
  for (const auto& r : plan["runs"]) {
    const TaskPaths t = task_paths(dir, r["id"]);
    std::map<std::string, std::string> row{{"run", r["id"]}, {"bed", r["bed"]}};
    row["state"] = to_string(view_task(t, nullptr).state);
    nlohmann::json a = nlohmann::json::object();
    for (const auto& kv : r["assignments"]) {
      const std::string k = kv[0];
      if (std::find(swept.begin(), swept.end(), k) == swept.end()) swept.push_back(k);
      row[k] = kv[1];
      a[k] = kv[1];
    }
    nlohmann::json summary;
    if (t.complete()) {
      std::ifstream in(t.output / "summary.json");
      summary = nlohmann::json::parse(in);
      std::map<std::string, std::string> flat;
      flatten(summary, "", flat);
      for (const auto& [k, v] : flat) result_names.insert(k), row["result:" + k] = v;
      ++with_results;
    }
    rows.push_back(row);
    runs.push_back({{"id", r["id"]},
                    {"bed", r["bed"]},
                    {"sweep", r.value("sweep", nlohmann::json())},
                    {"state", row["state"]},
                    {"assignments", a},
                    {"summary", summary}});
  }
  std::ofstream csv(dir / "results.csv");
  std::vector<std::string> cols{"run", "bed", "state"};
  cols.insert(cols.end(), swept.begin(), swept.end());
  for (const std::string& n : result_names) cols.push_back("result:" + n);
  for (std::size_t k = 0; k < cols.size(); ++k)
    csv << (k ? "," : "") << csv_cell(cols[k].rfind("result:", 0) == 0 ? cols[k].substr(7) : cols[k]);
  csv << "\n";
  for (auto& row : rows) {
    for (std::size_t k = 0; k < cols.size(); ++k) csv << (k ? "," : "") << csv_cell(row[cols[k]]);
    csv << "\n";
  }
  write_json_atomic((dir / "results.json").string(), {{"campaign", plan["name"]}, {"runs", runs}});
  os << "sid campaign: collected " << with_results << " of " << rows.size() << " runs into "
     << (dir / "results.csv").string() << " and results.json\n";
  return with_results;
}

std::string csv_cell(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

}  // namespace sid
