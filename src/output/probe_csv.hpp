#pragma once
// probes.csv: one row per accepted step, the time and every probe's values (output/probe.hpp).
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace poroheart {

// probes.csv, written by rank 0: one row per accepted step, flushed as it goes.
class ProbeCsv {
 public:
  ProbeCsv(const std::filesystem::path& file, const std::vector<std::string>& columns);
  // A restart: keeps the rows of an existing file up to time `resume_at` and appends after them
  // (a new file with the header if there is none).
  ProbeCsv(const std::filesystem::path& file, const std::vector<std::string>& columns, double resume_at);
  // Appends one row, written and flushed as one piece; InputError naming the file if it cannot be
  // written (disk full).
  void add(double t, const std::vector<double>& values);

 private:
  std::filesystem::path file_;
  std::ofstream out_;
};

}  // namespace poroheart
