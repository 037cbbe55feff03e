#include "core/parameters.hpp"

#include <stdexcept>

namespace poroheart {

double Params::operator[](const std::string& name) const {
  const auto it = values_.find(name);
  if (it == values_.end()) throw std::out_of_range("undeclared model parameter '" + name + "'");
  return it->second;
}

Params read_params(const ConfigNode& block, const std::vector<ParamSpec>& specs) {
  Params p;
  for (const auto& s : specs) {
    if (s.required) {
      p.set(s.name, block.number(s.name, s.range));
    } else {
      p.set(s.name, block.number(s.name, s.default_value, s.range));
    }
  }
  return p;
}

Params default_params(const std::vector<ParamSpec>& specs) {
  Params p;
  for (const auto& s : specs) p.set(s.name, s.default_value);
  return p;
}

}  // namespace poroheart
