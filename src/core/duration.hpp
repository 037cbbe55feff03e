#pragma once
// Wall-clock durations as users write them for job limits: "7200" (seconds), "45s", "90m", "2h",
// "1h30m", "1d12h", or the schedulers' "HH:MM:SS" / "MM:SS" (SLURM's --time form, without days).
#include <optional>
#include <string>

namespace poroheart {

// The duration in seconds (> 0), or nothing if `text` is not one of the forms above.
std::optional<double> parse_duration(const std::string& text);

// What parse_duration accepts, for error messages.
inline constexpr const char* kDurationForms = "a duration such as 7200 (seconds), 90m, 2h, 1h30m or 2:00:00";

}  // namespace poroheart
