// Small text helpers for error messages: "did you mean" suggestions and lists.
#pragma once
#include <string>
#include <vector>

namespace rslam {

std::size_t editDistance(const std::string& a, const std::string& b);
// Candidates sorted by edit distance to `word` (closest first; ties keep their order).
std::vector<std::string> closestFirst(const std::string& word, std::vector<std::string> candidates);
// " did you mean 'x'?" when a candidate is close enough to be a plausible typo, else "".
std::string didYouMean(const std::string& word, const std::vector<std::string>& candidates);
std::string joinQuoted(const std::vector<std::string>& items, const std::string& sep = ", ");

}  // namespace rslam
