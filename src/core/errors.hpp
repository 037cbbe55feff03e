#pragma once
// Errors the user can act on. Each maps to an exit code of the `poroheart` command:
//   InputError -> 2 (config, mesh, file or argument is wrong; the message names where and what)
//   SolveError -> 3 (Newton failed after step cuts, inverted element)
// Anything else escaping main is an internal error (exit 1).
#include <sstream>
#include <stdexcept>
#include <string>

namespace poroheart {

class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class SolveError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// "FILE:LINE: what" (line omitted when 0), the form compilers use, so editors can jump to it.
inline std::string at_location(const std::string& file, int line, const std::string& what) {
  if (line > 0) return file + ":" + std::to_string(line) + ": " + what;
  return file + ": " + what;
}

// A number as the messages write it (the stream's default format: 0.001, 1e+06).
inline std::string number_text(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

}  // namespace poroheart
