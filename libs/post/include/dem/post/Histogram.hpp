#pragma once
/// \file Histogram.hpp
/// Histograms with equal-width (linear) or equal-ratio (logarithmic) bins, and the probability
/// density they give: pdf_k = count_k / (N width_k), which integrates to 1 over the bins
/// (N the values inside the bins).

#include "dem/core/ParticleArrays.hpp"

#include <vector>

namespace dem::post {

enum class Binning { linear, logarithmic };

/// `count` + 1 edges from lo to hi (lo < hi): equal widths, or, logarithmic (0 < lo), equal
/// ratios hi/lo^(1/count). std::invalid_argument for count < 1 or a bad range.
std::vector<double> binEdges(double lo, double hi, int count, Binning binning);

/// The representative value of bin [lower, upper]: the midpoint (linear), the geometric mean
/// (logarithmic).
double binCentre(double lower, double upper, Binning binning);

struct Histogram {
    std::vector<double> edges;  ///< ascending, one more than counts
    std::vector<Index> counts;  ///< values in [e_k, e_k+1); the last bin also takes e_n
    Index below = 0;            ///< values < e_0
    Index above = 0;            ///< values > e_n
    Index inside() const;       ///< the sum of counts
};

/// Counts `values` into the bins of `edges` (ascending, at least two). NaN values are neither
/// inside nor outside: they are skipped.
Histogram histogram(std::vector<double> const& values, std::vector<double> edges);

}  // namespace dem::post
