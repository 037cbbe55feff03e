#pragma once
// When a run stops before t_end (and resumes later with `run --restart DIR`): on a stop signal
// (core/stop_signal.hpp) or when the next step would pass the wall-time limit
// (`run --max-wall-time`, config checkpoint.max_wall_time). The time loop asks before each step,
// collectively, so all ranks stop at the same step even when only one received the signal.
#include <mpi.h>

#include <chrono>
#include <deque>
#include <optional>
#include <string>

namespace poroheart {

class StopControl {
 public:
  using Clock = std::chrono::steady_clock;
  // `started`: when the run began (the limit counts from there); no limit: signals only.
  StopControl(MPI_Comm comm, std::optional<double> max_wall_time_s, Clock::time_point started);

  // The wall time of a step just taken (its failed attempts included) and of a checkpoint written.
  void step_taken(double seconds);
  void checkpoint_written(double seconds);
  // Collective: why the run must stop before its next step, or empty to go on. The next step is
  // predicted to take as long as the longest of the last few, and the stop itself as long as the
  // last checkpoint did (as one more step before the first checkpoint), plus half a second to
  // write the summary and exit.
  std::string reason() const;

 private:
  MPI_Comm comm_;
  std::optional<double> limit_;
  Clock::time_point started_;
  std::deque<double> recent_steps_;
  double checkpoint_s_ = 0.0;
};

}  // namespace poroheart
