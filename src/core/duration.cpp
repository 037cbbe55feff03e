#include "core/duration.hpp"

#include <cctype>
#include <cstdlib>
#include <vector>

namespace poroheart {
namespace {

// "1h30m", "90m", "7200", "45.5s": numbers each followed by a unit (d, h, m, s; none: seconds,
// only for a single number).
std::optional<double> parse_units(const std::string& text) {
  double total = 0.0;
  std::size_t i = 0, parts = 0;
  char last_unit = 0;
  const std::string order = "dhms";
  while (i < text.size()) {
    const char* begin = text.c_str() + i;
    char* end = nullptr;
    if (!std::isdigit(static_cast<unsigned char>(*begin)) && *begin != '.') return std::nullopt;
    const double value = std::strtod(begin, &end);
    i = static_cast<std::size_t>(end - text.c_str());
    ++parts;
    if (i == text.size()) {  // a bare number: seconds, and only on its own
      if (parts > 1) return std::nullopt;
      return value;
    }
    const char unit = static_cast<char>(std::tolower(static_cast<unsigned char>(text[i++])));
    const auto at = order.find(unit);
    if (at == std::string::npos || (last_unit && at <= order.find(last_unit))) return std::nullopt;
    last_unit = unit;
    total += value * (unit == 'd' ? 86400.0 : unit == 'h' ? 3600.0 : unit == 'm' ? 60.0 : 1.0);
  }
  return parts ? std::optional<double>(total) : std::nullopt;
}

// "2:00:00" or "30:00": fields of digits separated by ':', hours first.
std::optional<double> parse_clock(const std::string& text) {
  std::vector<std::string> fields(1);
  for (char c : text) {
    if (c == ':') {
      fields.emplace_back();
    } else if (std::isdigit(static_cast<unsigned char>(c))) {
      fields.back() += c;
    } else {
      return std::nullopt;
    }
  }
  if (fields.size() < 2 || fields.size() > 3) return std::nullopt;
  double total = 0.0;
  for (std::size_t k = 0; k < fields.size(); ++k) {
    if (fields[k].empty() || (k > 0 && (fields[k].size() != 2 || std::stoi(fields[k]) >= 60))) return std::nullopt;
    total = 60.0 * total + std::stod(fields[k]);
  }
  return total;
}

}  // namespace

std::optional<double> parse_duration(const std::string& text) {
  const auto seconds = text.find(':') != std::string::npos ? parse_clock(text) : parse_units(text);
  if (!seconds || !(*seconds > 0.0) || *seconds > 1e9) return std::nullopt;
  return seconds;
}

}  // namespace poroheart
