#pragma once
// Figures every run reports (summary.json, the progress line): CPU time and peak memory over
// all ranks, and durations in a readable form.
#include <mpi.h>

#include <chrono>
#include <string>
#include <vector>

namespace poroheart {

double cpu_seconds(MPI_Comm comm);  // user + system time, summed over ranks (collective)
double peak_rss_mb(MPI_Comm comm);  // largest peak resident set over ranks (collective)
double own_peak_rss_mb();           // this rank's peak resident set
// Rank 0: every rank's value, in rank order (empty on the other ranks). Collective.
std::vector<double> on_each_rank(double local, MPI_Comm comm);
std::string format_duration(double s);  // "4.2s", "42s", "3m07s", "1h05m"
// When this process started (the kernel's start time: loading the libraries and MPI's start-up count).
std::chrono::steady_clock::time_point process_start();

}  // namespace poroheart
