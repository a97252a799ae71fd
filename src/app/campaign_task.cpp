#include "app/campaign_task.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>

#include "app/campaign_layout.h"
#include "io/config.h"

extern char** environ;

namespace sid {

namespace fs = std::filesystem;

int spawn_logged(const std::vector<std::string>& argv, const std::string& log) {
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  posix_spawn_file_actions_adddup2(&fa, 1, 2);
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = -1;
  const int rc = posix_spawnp(&pid, args[0], &fa, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  if (rc != 0) {
    errno = rc;
    return -1;
  }
  return pid;
}

int wait_exit_code(int pid) {
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return 1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

namespace {

volatile sig_atomic_t g_child = 0;
volatile sig_atomic_t g_pending = 0;
volatile sig_atomic_t g_forwarded = 0;  // the stop signal that was passed on (0: none)

// A stop signal to the task goes to sid, which checkpoints and exits 75 (docs/checkpoints.md).
void forward(int sig) {
  g_forwarded = sig;
  if (g_child > 0)
    kill(static_cast<pid_t>(g_child), sig);
  else
    g_pending = sig;
}

double now_s() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

std::string host_name() {
  char buf[256] = {0};
  gethostname(buf, sizeof buf - 1);
  return buf;
}

// The Slurm job as squeue names it (array tasks as JOB_TASK), empty outside Slurm.
std::string slurm_job() {
  const char* a = std::getenv("SLURM_ARRAY_JOB_ID");
  const char* k = std::getenv("SLURM_ARRAY_TASK_ID");
  if (a && k) return std::string(a) + "_" + k;
  const char* j = std::getenv("SLURM_JOB_ID");
  return j ? j : "";
}

// The last line of sid's output that says what went wrong (else its last line).
std::string failure_reason(const fs::path& log, int rc) {
  std::ifstream in(log);
  std::string line, last, error;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    last = line;
    if (line.find("error") != std::string::npos || line.find("FAIL") != std::string::npos) error = line;
  }
  return "exit " + std::to_string(rc) + ": " + (error.empty() ? last : error);
}

const nlohmann::json* find_entry(const nlohmann::json& plan, const std::string& id) {
  for (const char* list : {"beds", "runs"})
    for (const auto& e : plan[list])
      if (e["id"] == id) return &e;
  return nullptr;
}

// What this task needs first: a run its bed, a re-settled bed its parent. Empty when it is there.
std::string missing_input(const fs::path& dir, const nlohmann::json& entry, bool is_bed) {
  const nlohmann::json& need = is_bed ? entry["parent"] : entry["bed"];
  if (need.is_null()) return "";
  const TaskPaths in = task_paths(dir, need.get<std::string>());
  if (in.complete()) return "";
  return "its bed " + in.id + " is not made (" + to_string(view_task(in, nullptr).state) + ")";
}

std::vector<std::string> sid_command(const nlohmann::json& plan, const TaskPaths& t, bool resume,
                                     const std::string& launcher) {
  std::vector<std::string> cmd;
  const int ranks = plan["ranks"].get<int>();
  if (launcher == "srun")
    cmd = {"srun"};
  else if (ranks > 1)
    cmd = {"mpirun", "--oversubscribe", "-np", std::to_string(ranks)};
  cmd.push_back(plan["sid"].get<std::string>());
  if (t.is_bed) {
    cmd.insert(cmd.end(), {"prepare", t.config.string(), "-o", t.output.string()});
    if (resume) cmd.push_back("--resume");
  } else if (resume) {
    cmd.insert(cmd.end(), {"run", "--resume", t.output.string()});
  } else {
    // The task's directory is the campaign's: an attempt cut before its first checkpoint starts over.
    cmd.insert(cmd.end(), {"run", t.config.string(), "-o", t.output.string(), "--overwrite"});
  }
  return cmd;
}

}  // namespace

int run_campaign_task(const fs::path& dir, const std::string& id, const std::string& launcher) {
  const nlohmann::json plan = read_campaign_json(dir);
  const nlohmann::json* entry = find_entry(plan, id);
  if (!entry) throw ConfigError(dir.string() + ": the campaign has no task " + id);
  const TaskPaths t = task_paths(dir, id);
  nlohmann::json rec = read_task_record(t);
  if (t.complete()) {  // sid writes summary.json last: a finished task submitted again
    if (rec.value("state", "") != "done") rec.update({{"state", "done"}, {"exit_code", 0}, {"reason", ""}});
    write_task_record(t, rec);
    return 0;
  }
  rec["attempts"] = rec.value("attempts", 0) + 1;
  rec.update({{"host", host_name()}, {"pid", getpid()}, {"slurm_job", slurm_job()}, {"started", now_s()}});
  if (const std::string miss = missing_input(dir, *entry, t.is_bed); !miss.empty()) {
    rec.update(
        {{"state", "failed"}, {"exit_code", 1}, {"reason", "not started: " + miss}, {"ended", now_s()}});
    write_task_record(t, rec);
    std::cerr << "sid campaign: " << id << ": not started: " << miss << "\n";
    return 1;
  }
  const bool resume = t.has_checkpoint();
  if (!resume && fs::exists(t.output)) fs::remove_all(t.output);  // a start that left no checkpoint
  const std::vector<std::string> cmd = sid_command(plan, t, resume, launcher);
  std::string text;
  for (const std::string& c : cmd) text += (text.empty() ? "" : " ") + c;
  rec.update({{"state", "running"}, {"command", text}, {"reason", ""}});
  write_task_record(t, rec);
  std::ofstream(t.log, std::ios::app)
      << "sid campaign: " << id << " attempt " << rec["attempts"] << ": " << text << "\n";
  for (int sig : {SIGTERM, SIGINT, SIGUSR1}) std::signal(sig, forward);
  const int pid = spawn_logged(cmd, t.log.string());
  if (pid < 0) throw std::runtime_error("cannot start " + cmd.front() + ": " + std::strerror(errno));
  g_child = pid;
  if (g_pending) kill(pid, g_pending);
  const int rc = wait_exit_code(pid);
  TaskState s = state_after_exit(rc);
  std::string reason = s == TaskState::kFailed ? failure_reason(t.log, rc) : "";
  // The stop came before sid had its handlers (killed by the very signal passed on): cut, not failed; with
  // no checkpoint the next submit starts it again.
  if (s == TaskState::kFailed && g_forwarded && rc == 128 + g_forwarded)
    s = TaskState::kCut, reason = "stopped while starting, before its first checkpoint";
  if (s == TaskState::kDone && !t.complete())
    s = TaskState::kFailed, reason = "sid exited 0 but left no summary";
  rec.update({{"state", to_string(s)}, {"exit_code", rc}, {"reason", reason}, {"ended", now_s()}});
  write_task_record(t, rec);
  return rc;
}

}  // namespace sid
