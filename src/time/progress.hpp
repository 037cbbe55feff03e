#pragma once
// The progress of a run on standard output (rank 0): on a terminal one line that updates in place
// (step, t, what the step did, elapsed, ETA); otherwise (a log file, a batch job) a line at every
// 5 % of the run and at its end, so that a run of 900 steps writes about 20 lines, not 900.
#include <chrono>
#include <string>

namespace poroheart {

class Progress {
 public:
  // quiet, or a rank other than 0: prints nothing. planned: the number of steps expected; the run
  // goes from t_begin (0, or a restart's time) to t_end.
  Progress(bool quiet, int rank, int planned, double t_begin, double t_end);
  // After an accepted step; `detail` is what the step did ("newton 3  |R| = 1.2e-08").
  void step(int step, double t, const std::string& detail = "");
  // A message between steps (a step cut): on a line of its own.
  void note(const std::string& message);
  // Ends the updating line on a terminal.
  void finish();

 private:
  bool on_ = false, tty_ = false, open_line_ = false;
  int planned_ = 1;
  double t_begin_ = 0.0, t_end_ = 1.0, last_fraction_ = -1.0;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace poroheart
