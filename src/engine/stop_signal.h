#pragma once
// SIGTERM / SIGUSR1 (Slurm's --signal) / SIGINT (Ctrl-C) as a collective stop request for the step loops of
// `sid run` and `sid prepare`: the handler only sets a flag; the ranks agree on it at a step boundary.
#include <csignal>
#include <cstdint>

#include "decomposition/communicator.h"

namespace sid {

inline volatile std::sig_atomic_t g_stop_signal = 0;
extern "C" inline void on_stop_signal(int sig) {
  g_stop_signal = sig;
}

// Installs (or, with false, removes) the handlers and clears the flag.
inline void catch_stop_signals(bool on) {
  g_stop_signal = 0;
  std::signal(SIGTERM, on ? on_stop_signal : SIG_DFL);
  std::signal(SIGUSR1, on ? on_stop_signal : SIG_DFL);
  std::signal(SIGINT, on ? on_stop_signal : SIG_DFL);  // Ctrl-C checkpoints too
}

// Catches stop signals while alive (a command's stepping and its setup); release() gives them back early.
class StopSignalScope {
 public:
  StopSignalScope() { catch_stop_signals(true); }
  ~StopSignalScope() { release(); }
  StopSignalScope(const StopSignalScope&) = delete;
  StopSignalScope& operator=(const StopSignalScope&) = delete;
  void release() {
    if (held_) catch_stop_signals(false);
    held_ = false;
  }

 private:
  bool held_ = true;
};

// Every rank gets the same answer. Polled every kStopPollSteps steps, so the collective stays off most steps.
constexpr std::uint64_t kStopPollSteps = 16;
inline bool stop_requested(Communicator& comm, std::uint64_t step) {
  if (step % kStopPollSteps != 0) return false;
  return comm.any(g_stop_signal != 0);
}

}  // namespace sid
