#pragma once
// `sid campaign submit`: the campaign's undone tasks, on this machine (`--local -j N`) or as Slurm job arrays
// (prepare -> impact -> collect). Both skip done tasks, resume cut ones and start the rest, through
// `sid campaign task` (campaign_task.h), so the state machine is the same.
#include <filesystem>
#include <nlohmann/json.hpp>

namespace sid {

// Runs everything here with at most `cores` cores busy (ranks per task from the plan), then collects.
// 0: all done; 75: stopped by SIGINT / SIGTERM (the tasks checkpointed: submit again to continue); 1: a
// failure.
int submit_local(const std::filesystem::path& dir, int cores);

// sbatch arrays per stage with dependencies; `dry` prints the scripts' sbatch lines without submitting.
int submit_slurm(const std::filesystem::path& dir, bool dry);

// The caller's Slurm jobs (array tasks as JOB_TASK) -> squeue state; null when squeue is not there.
nlohmann::json slurm_queue();

}  // namespace sid
