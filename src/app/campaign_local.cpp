// The local executor of `sid campaign submit --local -j N`: a task starts when its bed is finished, at most N
// cores busy; a stop signal is passed to the running tasks, which checkpoint, and submit exits 75.
#include <signal.h>
#include <sys/wait.h>

#include <cerrno>
#include <cstring>
#include <iostream>
#include <map>
#include <set>

#include "app/campaign_collect.h"
#include "app/campaign_layout.h"
#include "app/campaign_submit.h"
#include "app/campaign_task.h"

namespace sid {

namespace fs = std::filesystem;

namespace {

volatile sig_atomic_t g_stop = 0;
void on_stop(int) {
  g_stop = 1;
}

struct LocalTask {
  std::string id, needs;  // needs: the bed that must be finished first (empty: none)
};

std::vector<LocalTask> todo_tasks(const fs::path& dir, const nlohmann::json& plan,
                                  std::set<std::string>& done) {
  std::vector<LocalTask> todo;
  auto consider = [&](const std::string& id, const nlohmann::json& need) {
    const TaskView v = view_task(task_paths(dir, id), nullptr);
    if (v.state == TaskState::kDone) {
      done.insert(id);
      return;
    }
    if (v.state == TaskState::kRunning)
      throw std::runtime_error(id + " is running (pid " + std::to_string(v.record.value("pid", 0)) +
                               "): another submit works on this campaign");
    todo.push_back({id, need.is_null() ? "" : need.get<std::string>()});
  };
  for (const auto& b : plan["beds"]) consider(b["id"], b["parent"]);
  for (const auto& r : plan["runs"]) consider(r["id"], r["bed"]);
  return todo;
}

}  // namespace

int submit_local(const fs::path& dir, int cores) {
  const nlohmann::json plan = read_campaign_json(dir);
  const int ranks = plan["ranks"].get<int>();
  const int slots = std::max(1, cores / ranks);
  std::set<std::string> finished;  // done, failed or cut in this submission (or done before)
  std::vector<LocalTask> todo = todo_tasks(dir, plan, finished);
  std::cout << "sid campaign: " << todo.size() << " task(s) to do, " << finished.size() << " done; " << slots
            << " at a time (" << ranks << " rank(s) each)\n"
            << std::flush;
  struct sigaction sa {};
  sa.sa_handler = on_stop;
  for (int sig : {SIGINT, SIGTERM}) sigaction(sig, &sa, nullptr);  // no SA_RESTART: waitpid returns
  const std::string self = plan["sid"].get<std::string>();
  std::map<int, std::string> running;  // pid -> task
  int failed = 0, cut = 0;
  std::size_t next = 0;
  bool forwarded = false;
  while (next < todo.size() || !running.empty()) {
    if (g_stop && !forwarded) {
      for (const auto& [p, id] : running) kill(p, SIGTERM);  // each task passes it to sid, which checkpoints
      forwarded = true;
    }
    // Start what is ready, in plan order (beds before runs), while slots are free.
    for (std::size_t k = next; !g_stop && k < todo.size() && static_cast<int>(running.size()) < slots; ++k) {
      if (todo[k].id.empty() || (!todo[k].needs.empty() && !finished.count(todo[k].needs))) continue;
      const int pid =
          spawn_logged({self, "campaign", "task", dir.string(), todo[k].id, "--launcher", "local"},
                       (dir / "submit.log").string());
      if (pid < 0)
        throw std::runtime_error("cannot start sid campaign task: " + std::string(std::strerror(errno)));
      std::cout << "sid campaign: started " << todo[k].id << "\n" << std::flush;
      running[pid] = todo[k].id;
      todo[k].id.clear();
    }
    while (next < todo.size() && todo[next].id.empty()) ++next;
    if (g_stop && running.empty()) break;
    int status = 0;
    const int pid = waitpid(-1, &status, 0);
    if (pid < 0) {
      if (errno != EINTR) break;
      continue;
    }
    const int rc = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    const std::string id = running[pid];
    running.erase(pid);
    finished.insert(id);
    const TaskState s = state_after_exit(rc);
    failed += s == TaskState::kFailed;
    cut += s == TaskState::kCut;
    std::cout << "sid campaign: " << id << " " << to_string(s)
              << (rc ? " (exit " + std::to_string(rc) + ")" : "") << "\n"
              << std::flush;
  }
  if (g_stop) {
    std::cout << "sid campaign: stopped; " << cut
              << " task(s) cut with a checkpoint: submit again to continue\n";
    return 75;
  }
  collect_campaign(dir, std::cout);
  return failed || cut ? 1 : 0;
}

}  // namespace sid
