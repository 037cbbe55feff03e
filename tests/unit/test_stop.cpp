// Stopping a run early (core/duration, core/stop_signal, time/stop_control): job-limit durations
// as users write them, and the stop decision for a signal and for the wall-time limit.
#include <gtest/gtest.h>

#include <csignal>
#include <cstdlib>
#include <thread>

#include "core/duration.hpp"
#include "core/stop_signal.hpp"
#include "time/stop_control.hpp"

using namespace poroheart;

TEST(Duration, FormsUsersWrite) {
  EXPECT_EQ(parse_duration("7200"), 7200.0);
  EXPECT_EQ(parse_duration("45s"), 45.0);
  EXPECT_EQ(parse_duration("90m"), 5400.0);
  EXPECT_EQ(parse_duration("2h"), 7200.0);
  EXPECT_EQ(parse_duration("1h30m"), 5400.0);
  EXPECT_EQ(parse_duration("1d12h"), 129600.0);
  EXPECT_EQ(parse_duration("0.5h"), 1800.0);
  EXPECT_EQ(parse_duration("2:00:00"), 7200.0);
  EXPECT_EQ(parse_duration("30:00"), 1800.0);
  EXPECT_EQ(parse_duration("0:05"), 5.0);
}

TEST(Duration, RejectsWhatIsNotOne) {
  for (const char* bad : {"", "0", "-5", "2 hours", "h", "2x", "30m2h", "2h30", "1:5", "1:60", "1:2:3:4", "abc",
                          "nan", "inf", "1e300"})
    EXPECT_FALSE(parse_duration(bad).has_value()) << bad;
}

TEST(StopControl, NoLimitNoSignalGoesOn) {
  StopControl stop(MPI_COMM_WORLD, std::nullopt, StopControl::Clock::now());
  stop.step_taken(1e6);
  EXPECT_EQ(stop.reason(), "");
}

// The next step is predicted from the longest recent step, the stop from the last checkpoint.
TEST(StopControl, WallTimeLimitFromTheMeasuredSteps) {
  const auto started = StopControl::Clock::now() - std::chrono::seconds(100);
  StopControl stop(MPI_COMM_WORLD, 110.0, started);  // 10 s left
  EXPECT_EQ(stop.reason(), "");                      // nothing measured yet
  stop.step_taken(2.0);
  stop.checkpoint_written(1.0);
  EXPECT_EQ(stop.reason(), "");  // 100 + 2 + 1 + 0.5 < 110
  stop.step_taken(9.0);          // one slow step: the next may be as slow
  EXPECT_NE(stop.reason().find("wall-time limit"), std::string::npos);
  for (int i = 0; i < 10; ++i) stop.step_taken(1.0);  // it leaves the window of recent steps
  EXPECT_EQ(stop.reason(), "");
}

// In a child process (a death test), so that no other test runs with the handler and the noted signal.
TEST(StopControl, ASignalStopsAndNamesIt) {
  auto signalled = [] {
    install_stop_handlers();
    StopControl stop(MPI_COMM_WORLD, std::nullopt, StopControl::Clock::now());
    bool ok = stop.reason().empty() && stop_signal() == 0;
    std::raise(SIGUSR1);  // noted, not fatal
    ok = ok && stop_signal() == SIGUSR1 && stop.reason() == "SIGUSR1 received" &&
         stop_signal_anywhere(MPI_COMM_WORLD) == SIGUSR1 && !stop_overdue_anywhere(MPI_COMM_WORLD, 60.0);
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    ok = ok && stop_overdue_anywhere(MPI_COMM_WORLD, 0.01);
    if (ok) std::raise(SIGTERM);  // the second signal: its default action ends the process
    std::exit(1);                 // reached only when a check above failed
  };
  EXPECT_EXIT(signalled(), ::testing::KilledBySignal(SIGTERM), "");
  EXPECT_EQ(stop_signal(), 0);  // this process saw none
}
