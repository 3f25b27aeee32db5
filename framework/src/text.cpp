#include "rslam/framework/text.hpp"

#include <algorithm>
#include <numeric>

namespace rslam {

std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  std::iota(prev.begin(), prev.end(), 0);
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t sub = prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, sub});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

std::vector<std::string> closestFirst(const std::string& word, std::vector<std::string> candidates) {
  std::stable_sort(candidates.begin(), candidates.end(), [&](const std::string& x, const std::string& y) {
    return editDistance(word, x) < editDistance(word, y);
  });
  return candidates;
}

std::string didYouMean(const std::string& word, const std::vector<std::string>& candidates) {
  if (candidates.empty()) return "";
  const auto sorted = closestFirst(word, candidates);
  const std::size_t d = editDistance(word, sorted.front());
  // A typo changes a few characters; beyond a third of the word it is a different word.
  const std::size_t limit = std::max<std::size_t>(2, word.size() / 3);
  bool prefix = sorted.front().rfind(word, 0) == 0 || word.rfind(sorted.front(), 0) == 0;
  if (d <= limit || prefix) return " did you mean '" + sorted.front() + "'?";
  return "";
}

std::string joinQuoted(const std::vector<std::string>& items, const std::string& sep) {
  std::string s;
  for (const auto& i : items) s += (s.empty() ? "" : sep) + "'" + i + "'";
  return s.empty() ? "(none)" : s;
}

}  // namespace rslam
