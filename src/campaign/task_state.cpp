#include "campaign/task_state.h"

namespace sid {

namespace {
constexpr const char* kNames[] = {"pending", "queued", "running", "requeued", "cut", "done", "failed"};
}

std::string to_string(TaskState s) {
  return kNames[static_cast<int>(s)];
}

TaskState task_state_from_string(const std::string& s) {
  for (int k = 0; k < 7; ++k)
    if (s == kNames[k]) return static_cast<TaskState>(k);
  return TaskState::kPending;
}

TaskState state_after_exit(int exit_code) {
  if (exit_code == 0) return TaskState::kDone;
  if (exit_code == 75) return TaskState::kCut;  // EX_TEMPFAIL: sid wrote a checkpoint (docs/checkpoints.md)
  return TaskState::kFailed;
}

Observed observe(const TaskFacts& f) {
  switch (f.recorded) {
    case TaskState::kDone:
      if (f.complete) return {TaskState::kDone, ""};
      return {TaskState::kFailed, "recorded done but its outputs are missing"};
    case TaskState::kRunning:
      if (f.claimant == Liveness::kAlive || f.claimant == Liveness::kUnknown)
        return {TaskState::kRunning, ""};
      if (f.claimant == Liveness::kQueued) return {TaskState::kRequeued, ""};
      // Killed without a word (SIGKILL, a lost node): what is on disk decides.
      if (f.checkpoint) return {TaskState::kCut, "its process ended without recording an exit"};
      return {TaskState::kFailed, "its process ended without recording an exit, and left no checkpoint"};
    case TaskState::kCut:
    case TaskState::kRequeued:
      if (f.claimant == Liveness::kQueued) return {TaskState::kRequeued, ""};
      if (f.claimant == Liveness::kAlive) return {TaskState::kRunning, ""};
      return {TaskState::kCut, ""};
    case TaskState::kFailed:
      return {TaskState::kFailed, ""};
    case TaskState::kPending:
    case TaskState::kQueued:
      if (f.claimant == Liveness::kQueued) return {TaskState::kQueued, ""};
      if (f.claimant == Liveness::kAlive) return {TaskState::kRunning, ""};
      return {TaskState::kPending, ""};
  }
  return {TaskState::kPending, ""};
}

TaskAction next_action(TaskState s, bool checkpoint) {
  switch (s) {
    case TaskState::kDone:
    case TaskState::kQueued:
    case TaskState::kRunning:
    case TaskState::kRequeued:
      return TaskAction::kSkip;
    case TaskState::kCut:
      return checkpoint ? TaskAction::kResume : TaskAction::kStart;
    case TaskState::kFailed:
      return checkpoint ? TaskAction::kResume : TaskAction::kStart;
    case TaskState::kPending:
      return checkpoint ? TaskAction::kResume : TaskAction::kStart;
  }
  return TaskAction::kStart;
}

}  // namespace sid
