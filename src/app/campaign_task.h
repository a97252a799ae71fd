#pragma once
// One campaign task (make a bed, do a run) as both executors start it: `sid campaign task DIR ID`. It decides
// start or resume from the files, records running / done / cut / failed (with the reason) in task.json, runs
// sid under the launcher with its output in log.txt, forwards stop signals to it and exits with sid's code.
#include <filesystem>
#include <string>
#include <vector>

namespace sid {

// launcher: "local" (mpirun -np ranks above 1 rank) or "srun" (the job's tasks).
int run_campaign_task(const std::filesystem::path& dir, const std::string& id, const std::string& launcher);

// Starts argv (PATH lookup) with stdout and stderr appended to `log`; returns the pid, or -1 (errno set).
int spawn_logged(const std::vector<std::string>& argv, const std::string& log);
// Waits for pid; its exit code, or 128 + the signal that ended it. Retries on EINTR.
int wait_exit_code(int pid);

}  // namespace sid
