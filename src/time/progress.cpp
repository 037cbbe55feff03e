#include "time/progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

#include "time/run_stats.hpp"

namespace poroheart {

namespace {
constexpr double kLogEvery = 0.05;  // of the run, between lines when not on a terminal
}

Progress::Progress(bool quiet, int rank, int planned, double t_begin, double t_end)
    : on_(!quiet && rank == 0),
      tty_(on_ && isatty(STDOUT_FILENO)),
      planned_(std::max(planned, 1)),
      t_begin_(t_begin),
      t_end_(t_end) {}

void Progress::step(int step, double t, const std::string& detail) {
  if (!on_) return;
  const double fraction = (t - t_begin_) / (t_end_ - t_begin_);
  const bool last = t >= t_end_ * (1.0 - 1e-12);
  if (!tty_ && !last && fraction < last_fraction_ + kLogEvery) return;
  last_fraction_ = fraction;
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double eta = fraction > 0.0 ? elapsed / fraction * (1.0 - fraction) : 0.0;
  std::printf("%sstep %d/%d  t = %.6g  %s%selapsed %s  ETA %s%s", tty_ ? "\r" : "", step, std::max(planned_, step), t,
              detail.c_str(), detail.empty() ? "" : "  ", format_duration(elapsed).c_str(),
              format_duration(eta).c_str(), tty_ ? "   " : "\n");
  std::fflush(stdout);
  open_line_ = tty_;
}

void Progress::note(const std::string& message) {
  if (!on_) return;
  std::printf("%s%s\n", open_line_ ? "\n" : "", message.c_str());
  std::fflush(stdout);
  open_line_ = false;
}

void Progress::finish() {
  if (open_line_) std::printf("\n");
  open_line_ = false;
}

}  // namespace poroheart
