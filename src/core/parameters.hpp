#pragma once
// Declared model parameters (FEBio ADD_PARAMETER, 4C's YAML spec): one declaration drives
// validation, error messages and `poroheart models --describe`.
#include <map>
#include <string>
#include <vector>

#include "core/config.hpp"

namespace poroheart {

struct ParamSpec {
  std::string name;
  std::string unit;
  double default_value = 0.0;
  Range range;
  std::string doc;
  bool required = false;  // no default: the config must give it
};

// A key that is not a number (a file, a sub-block), read by the model itself from its config
// block; declared so that `poroheart models --describe` lists it.
struct KeySpec {
  std::string name;
  std::string doc;
};

class Params {
 public:
  double operator[](const std::string& name) const;  // throws std::out_of_range for undeclared names
  void set(const std::string& name, double v) { values_[name] = v; }
  const std::map<std::string, double>& values() const { return values_; }

 private:
  std::map<std::string, double> values_;
};

// Reads every declared parameter from `block` (defaults where absent), with range checks.
Params read_params(const ConfigNode& block, const std::vector<ParamSpec>& specs);

// Defaults only (for tests and for models built in code).
Params default_params(const std::vector<ParamSpec>& specs);

}  // namespace poroheart
