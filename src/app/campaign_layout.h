#pragma once
// A campaign directory on disk (docs/campaigns.md): campaign.json (the expanded plan), beds/ID and runs/ID
// with their config.toml, sid's output (bed/, out/), log.txt and task.json (the task's state record).
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "campaign/task_state.h"

namespace sid {

struct TaskPaths {
  std::string id;
  bool is_bed = false;
  std::filesystem::path dir, config, output, log, record;
  // sid's completion files: summary.json (and bed.h5 for a bed).
  bool complete() const;
  // A checkpoint sid can continue from (a run's checkpoints/, a bed's prepare_checkpoint.h5).
  bool has_checkpoint() const;
};

TaskPaths task_paths(const std::filesystem::path& campaign_dir, const std::string& id);

// The expanded plan written by plan/submit; throws ConfigError when DIR is no campaign directory.
nlohmann::json read_campaign_json(const std::filesystem::path& dir);

// task.json: state, attempts, exit_code, reason, host, pid, slurm_job, started, ended.
nlohmann::json read_task_record(const TaskPaths& t);
void write_task_record(const TaskPaths& t, const nlohmann::json& rec);

// The task's state from its record, its files and whether its claimant (pid on this host, Slurm job in
// `queue`: job id -> squeue state) still exists.
struct TaskView {
  TaskState state;
  std::string note;  // a failure's reason, or why the state was inferred
  nlohmann::json record;
};
TaskView view_task(const TaskPaths& t, const nlohmann::json& queue);

// The ids of every bed and run of the plan, beds first.
std::vector<std::string> task_ids(const nlohmann::json& plan);

}  // namespace sid
