#include "output/probe_csv.hpp"

#include <cstdlib>
#include <iomanip>
#include <sstream>

#include "core/errors.hpp"

namespace poroheart {

ProbeCsv::ProbeCsv(const std::filesystem::path& file, const std::vector<std::string>& columns)
    : file_(file), out_(file) {
  if (!out_) throw InputError(file.string() + ": cannot write the probe file");
  out_ << "time";
  for (const auto& c : columns) out_ << "," << c;
  out_ << "\n" << std::setprecision(17);
}

ProbeCsv::ProbeCsv(const std::filesystem::path& file, const std::vector<std::string>& columns, double resume_at)
    : file_(file) {
  std::vector<std::string> kept;
  {
    std::ifstream in(file);
    std::string line;
    if (in && std::getline(in, line)) {
      kept.push_back(line);  // the header
      while (std::getline(in, line))
        if (!line.empty() && std::strtod(line.c_str(), nullptr) <= resume_at * (1 + 1e-12) + 1e-300) kept.push_back(line);
    }
  }
  out_.open(file, std::ios::trunc);
  if (!out_) throw InputError(file.string() + ": cannot write the probe file");
  if (kept.empty()) {
    out_ << "time";
    for (const auto& c : columns) out_ << "," << c;
    out_ << "\n";
  }
  for (const auto& l : kept) out_ << l << "\n";
  out_ << std::setprecision(17);
  out_.flush();
}

void ProbeCsv::add(double t, const std::vector<double>& values) {
  std::ostringstream row;
  row << std::setprecision(17) << t;
  for (double v : values) row << "," << v;
  row << "\n";
  out_ << row.str();
  out_.flush();
  if (!out_) throw InputError(file_.string() + ": cannot write the probe file (disk full?)");
}

}  // namespace poroheart
