#include "core/suggest.hpp"

#include <algorithm>
#include <cctype>

namespace poroheart {

int edit_distance(const std::string& a, const std::string& b) {
  std::vector<int> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = static_cast<int>(j);
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = static_cast<int>(i);
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const bool same = std::tolower(static_cast<unsigned char>(a[i - 1])) ==
                        std::tolower(static_cast<unsigned char>(b[j - 1]));
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (same ? 0 : 1)});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

std::string closest_match(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best;
  int best_distance = 1 << 30, best_edit = 1 << 30;
  for (const auto& c : candidates) {
    const int edit = edit_distance(word, c);
    int d = edit;
    // A candidate that starts with the word (or contains it) is a good guess too.
    if (c.find(word) != std::string::npos || word.find(c) != std::string::npos) d = std::min(d, 1);
    // Ties go to the smaller true edit distance ('guccione_isochorc' -> 'guccione_isochoric',
    // not the contained 'guccione').
    if (d < best_distance || (d == best_distance && edit < best_edit)) best_distance = d, best_edit = edit, best = c;
  }
  const int tolerance = std::max<int>(2, static_cast<int>(word.size()) / 3);
  return best_distance <= tolerance ? best : std::string{};
}

std::string did_you_mean(const std::string& word, const std::vector<std::string>& candidates) {
  const std::string m = closest_match(word, candidates);
  return m.empty() ? std::string{} : " (did you mean '" + m + "'?)";
}

std::string join(const std::vector<std::string>& items, const std::string& sep) {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i) out += (i ? sep : "") + items[i];
  return out;
}

}  // namespace poroheart
