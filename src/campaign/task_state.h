#pragma once
// The state machine of one campaign task (a bed to make or a run to do), the same for local and Slurm
// execution: what its record and its files say it is, and what `submit` does with it next. Pure.
#include <string>

namespace sid {

enum class TaskState { kPending, kQueued, kRunning, kRequeued, kCut, kDone, kFailed };
std::string to_string(TaskState s);
TaskState task_state_from_string(const std::string& s);  // unknown text: kPending

// The exit of sid: 0 done, 75 stopped by a signal with a checkpoint (cut), anything else failed.
TaskState state_after_exit(int exit_code);

// Whether the process or job that last claimed the task still exists (local pid / Slurm queue).
enum class Liveness { kUnknown, kAlive, kQueued, kGone };

struct TaskFacts {
  TaskState recorded = TaskState::kPending;  // from its task.json (kPending: none)
  bool complete = false;                     // its outputs are all there (summary.json, bed.h5)
  bool checkpoint = false;                   // a checkpoint to resume from
  Liveness claimant = Liveness::kUnknown;
};

struct Observed {
  TaskState state;
  std::string note;  // why it is in that state when the record alone does not say it
};
Observed observe(const TaskFacts& f);

enum class TaskAction { kSkip, kStart, kResume };
// kSkip for done and in-flight (queued, running, requeued) tasks; a cut task (or a failed one with a
// checkpoint) resumes.
TaskAction next_action(TaskState s, bool checkpoint);

}  // namespace sid
