#include "app/campaign_layout.h"

#include <signal.h>
#include <unistd.h>

#include <fstream>

#include "io/config.h"
#include "io/summary.h"

namespace sid {

namespace fs = std::filesystem;

TaskPaths task_paths(const fs::path& campaign_dir, const std::string& id) {
  TaskPaths t;
  t.id = id;
  t.is_bed = id.rfind("bed", 0) == 0;
  t.dir = campaign_dir / (t.is_bed ? "beds" : "runs") / id;
  t.config = t.dir / "config.toml";
  t.output = t.dir / (t.is_bed ? "bed" : "out");
  t.log = t.dir / "log.txt";
  t.record = t.dir / "task.json";
  return t;
}

bool TaskPaths::complete() const {
  return fs::exists(output / "summary.json") && (!is_bed || fs::exists(output / "bed.h5"));
}

bool TaskPaths::has_checkpoint() const {
  if (is_bed) return fs::exists(output / "prepare_checkpoint.h5") && !fs::exists(output / "bed.h5");
  if (!fs::is_directory(output / "checkpoints")) return false;
  for (const auto& e : fs::directory_iterator(output / "checkpoints"))
    if (e.path().extension() == ".h5" && e.path().filename().string().rfind("step_", 0) == 0) return true;
  return false;
}

nlohmann::json read_campaign_json(const fs::path& dir) {
  std::ifstream in(dir / "campaign.json");
  if (!in)
    throw ConfigError(dir.string() + ": not a campaign directory (no campaign.json; run sid campaign plan)");
  return nlohmann::json::parse(in);
}

nlohmann::json read_task_record(const TaskPaths& t) {
  std::ifstream in(t.record);
  if (!in) return nlohmann::json::object();
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  return j.is_discarded() ? nlohmann::json::object() : j;
}

void write_task_record(const TaskPaths& t, const nlohmann::json& rec) {
  write_json_atomic(t.record.string(), rec);
}

namespace {

std::string host_name() {
  char buf[256] = {0};
  gethostname(buf, sizeof buf - 1);
  return buf;
}

// Is the task's claimant still there: its Slurm job in the queue, or its process on this host.
Liveness claimant(const nlohmann::json& rec, const nlohmann::json& queue) {
  const std::string job = rec.value("slurm_job", "");
  if (!job.empty() && queue.is_object()) {
    if (!queue.contains(job)) return Liveness::kGone;
    const std::string st = queue[job].get<std::string>();
    return st == "RUNNING" || st == "COMPLETING" ? Liveness::kAlive : Liveness::kQueued;
  }
  const long pid = rec.value("pid", 0L);
  if (pid <= 0 || rec.value("host", "") != host_name()) return Liveness::kUnknown;
  return kill(static_cast<pid_t>(pid), 0) == 0 ? Liveness::kAlive : Liveness::kGone;
}

}  // namespace

TaskView view_task(const TaskPaths& t, const nlohmann::json& queue) {
  const nlohmann::json rec = read_task_record(t);
  TaskFacts f;
  f.recorded = task_state_from_string(rec.value("state", "pending"));
  f.complete = t.complete();
  f.checkpoint = t.has_checkpoint();
  f.claimant = claimant(rec, queue);
  const Observed o = observe(f);
  std::string note = o.note.empty() && o.state == TaskState::kFailed ? rec.value("reason", "") : o.note;
  return {o.state, note, rec};
}

std::vector<std::string> task_ids(const nlohmann::json& plan) {
  std::vector<std::string> ids;
  for (const auto& b : plan["beds"]) ids.push_back(b["id"]);
  for (const auto& r : plan["runs"]) ids.push_back(r["id"]);
  return ids;
}

}  // namespace sid
