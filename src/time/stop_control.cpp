#include "time/stop_control.hpp"

#include <algorithm>

#include "core/stop_signal.hpp"
#include "time/run_stats.hpp"

namespace poroheart {

namespace {
constexpr std::size_t kRecentSteps = 10;
constexpr double kExitSeconds = 0.5;  // summary.json, closing the files, MPI's finalisation
}

StopControl::StopControl(MPI_Comm comm, std::optional<double> max_wall_time_s, Clock::time_point started)
    : comm_(comm), limit_(max_wall_time_s), started_(started) {}

void StopControl::step_taken(double seconds) {
  recent_steps_.push_back(seconds);
  if (recent_steps_.size() > kRecentSteps) recent_steps_.pop_front();
}

void StopControl::checkpoint_written(double seconds) { checkpoint_s_ = seconds; }

std::string StopControl::reason() const {
  // One reduction for both: [signal number, the limit would be passed].
  int local[2] = {stop_signal(), 0};
  const double elapsed = std::chrono::duration<double>(Clock::now() - started_).count();
  const double next_step = recent_steps_.empty() ? 0.0 : *std::max_element(recent_steps_.begin(), recent_steps_.end());
  // Before any checkpoint was timed, the checkpoint is taken to cost one more step.
  const double stopping = (checkpoint_s_ > 0.0 ? checkpoint_s_ : next_step) + kExitSeconds;
  if (limit_ && elapsed + next_step + stopping > *limit_) local[1] = 1;
  int any[2];
  MPI_Allreduce(local, any, 2, MPI_INT, MPI_MAX, comm_);
  if (any[0]) return signal_name(any[0]) + " received";
  if (any[1])
    return "the wall-time limit of " + format_duration(*limit_) + " would be passed by the next step (elapsed " +
           format_duration(elapsed) + ", the longest of the last steps " + format_duration(next_step) + ")";
  return "";
}

}  // namespace poroheart
