#include "dem/post/Histogram.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace dem::post {

std::vector<double> binEdges(double lo, double hi, int count, Binning binning) {
    if (count < 1) throw std::invalid_argument("a histogram needs at least one bin");
    if (!(lo < hi) || !std::isfinite(lo) || !std::isfinite(hi)) throw std::invalid_argument("bins need lo < hi");
    if (binning == Binning::logarithmic && !(lo > 0.0)) {
        throw std::invalid_argument("logarithmic bins need a positive lower end");
    }
    std::vector<double> edges(static_cast<std::size_t>(count) + 1);
    for (int k = 0; k <= count; ++k) {
        double const s = static_cast<double>(k) / count;
        edges[static_cast<std::size_t>(k)] =
            binning == Binning::linear ? lo + s * (hi - lo) : lo * std::pow(hi / lo, s);
    }
    edges.front() = lo;  // exact ends, whatever the rounding
    edges.back() = hi;
    return edges;
}

double binCentre(double lower, double upper, Binning binning) {
    return binning == Binning::linear ? 0.5 * (lower + upper) : std::sqrt(lower * upper);
}

Index Histogram::inside() const { return std::accumulate(counts.begin(), counts.end(), Index{0}); }

Histogram histogram(std::vector<double> const& values, std::vector<double> edges) {
    if (edges.size() < 2 || !std::is_sorted(edges.begin(), edges.end())) {
        throw std::invalid_argument("a histogram needs at least two ascending edges");
    }
    Histogram h;
    h.edges = std::move(edges);
    h.counts.assign(h.edges.size() - 1, 0);
    for (double v : values) {
        if (std::isnan(v)) continue;
        if (v < h.edges.front()) {
            ++h.below;
        } else if (v > h.edges.back()) {
            ++h.above;
        } else {
            // The last edge <= v; v == e_n goes to the last bin.
            auto const k = std::upper_bound(h.edges.begin(), h.edges.end(), v) - h.edges.begin() - 1;
            ++h.counts[std::min(static_cast<std::size_t>(k), h.counts.size() - 1)];
        }
    }
    return h;
}

}  // namespace dem::post
