#include "EditDistance.hpp"

#include <algorithm>

namespace dem::caseio::detail {

std::size_t editDistance(std::string_view a, std::string_view b)
{
    // Three rows of the dynamic-programming table: i-2, i-1 and i.
    std::size_t const n = b.size();
    std::vector<std::size_t> beforePrevious(n + 1), previous(n + 1), current(n + 1);
    for (std::size_t j = 0; j <= n; ++j) {
        previous[j] = j;
    }
    for (std::size_t i = 1; i <= a.size(); ++i) {
        current[0] = i;
        for (std::size_t j = 1; j <= n; ++j) {
            std::size_t const substitution = a[i - 1] == b[j - 1] ? 0 : 1;
            current[j] = std::min({previous[j] + 1, current[j - 1] + 1,
                                   previous[j - 1] + substitution});
            if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) {
                current[j] = std::min(current[j], beforePrevious[j - 2] + 1);
            }
        }
        std::swap(beforePrevious, previous);
        std::swap(previous, current);
    }
    return previous[n];
}

std::optional<std::string> nearestMatch(std::string_view word,
                                        std::vector<std::string> const& candidates)
{
    std::optional<std::string> best;
    std::size_t bestDistance = 0;
    for (std::string const& candidate : candidates) {
        if (candidate == word) {
            continue;
        }
        std::size_t const distance = editDistance(word, candidate);
        std::size_t const longer = std::max(word.size(), candidate.size());
        std::size_t const tolerance = std::max<std::size_t>(1, (longer + 1) / 2);
        if (distance <= tolerance && (!best || distance < bestDistance)) {
            best = candidate;
            bestDistance = distance;
        }
    }
    return best;
}

}  // namespace dem::caseio::detail
