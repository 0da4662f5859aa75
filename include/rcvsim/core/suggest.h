// "Did you mean" for every loader: scenarios, vehicle files, scripts and bindings.
#pragma once

#include <string>
#include <vector>

namespace rcvsim {

/// The candidate closest to `word` (case-insensitive; a swapped pair of letters is one edit),
/// or empty when none is close enough to be a plausible typo.
std::string closestMatch(const std::string& word, const std::vector<std::string>& candidates);
/// " (did you mean `match`?)" for the closest candidate, or empty.
std::string didYouMean(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace rcvsim
