#pragma once
/// \file EditDistance.hpp
/// "Did you mean ...?" suggestions for misspelt keywords and options. Internal to dem_caseio.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace dem::caseio::detail {

/// The optimal-string-alignment distance between `a` and `b`: the fewest insertions, deletions,
/// substitutions and swaps of two adjacent characters that turn one into the other.
std::size_t editDistance(std::string_view a, std::string_view b);

/// The candidate nearest to `word`, if it is close enough to be a plausible misspelling: at most
/// half the length of the longer of the two (rounded up) edits away. Ties go to the earlier
/// candidate. `word` itself is never suggested.
std::optional<std::string> nearestMatch(std::string_view word,
                                        std::vector<std::string> const& candidates);

}  // namespace dem::caseio::detail
