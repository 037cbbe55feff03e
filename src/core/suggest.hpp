#pragma once
// "Did you mean ...?" for unknown keys and model names.
#include <string>
#include <vector>

namespace poroheart {

// Edit (Levenshtein) distance between two strings, case-insensitive.
int edit_distance(const std::string& a, const std::string& b);

// The candidate closest to `word`, or "" when none is reasonably close.
std::string closest_match(const std::string& word, const std::vector<std::string>& candidates);

// " (did you mean 'x'?)" or "" — ready to append to a message.
std::string did_you_mean(const std::string& word, const std::vector<std::string>& candidates);

// "a, b, c"
std::string join(const std::vector<std::string>& items, const std::string& sep = ", ");

}  // namespace poroheart
