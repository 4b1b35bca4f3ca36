#pragma once
/// \file ForcePdf.hpp
/// The probability density functions of the contact forces (paper section 3.2, Figs. 6 and 7),
/// in units of <m> g, for one region.
///
/// Normal force: one PDF over both signs, divided at f_n = 0 as in the paper's Fig. 6. The
/// tensile forces (f_n < 0) are binned by magnitude and written as negative f, then come the
/// compressive forces (f_n > 0); pdf_k = count_k / (N width_k) with N the normal forces binned
/// (both signs), so the whole PDF integrates to 1 and its part at f < 0 is the tensile share.
/// Tangential force: the PDF of |f_t| over the pairs that carry one (|f_t| > 0).
/// Exact zeros (f_n = 0; f_t = 0, e.g. a liquid bridge across a gap) and forces outside the
/// bins are left out of the PDFs and counted in the summary. The bins are shared by the two
/// regions of a time (forceBins over both), so their PDFs compare bin by bin.

#include "dem/post/ForcePdfSettings.hpp"
#include "dem/post/ForceSamples.hpp"
#include "dem/post/Histogram.hpp"

#include <array>
#include <vector>

namespace dem::post {

struct PdfBin {
    double f = 0;        ///< the bin's representative force (midpoint, or geometric mean) [<m> g]
    double lower = 0;    ///< the bin's lower edge [<m> g]
    double upper = 0;    ///< the bin's upper edge [<m> g]
    double density = 0;  ///< pdf [1/(<m> g)]
    Index count = 0;     ///< the forces in the bin
};

/// The bin edges of the three kinds of force, by magnitude, ascending (empty: no bins).
struct ForceBins {
    Binning binning = Binning::linear;
    std::vector<double> tensile;      ///< |f_n| of tensile forces
    std::vector<double> compressive;  ///< f_n of compressive forces
    std::vector<double> tangential;   ///< |f_t|
};

/// The bins for `samples` (both regions) under `settings` (see ForcePdfSettings.hpp). Where a
/// range is not given it is the extent of the data: 0 (linear) or the smallest non-zero
/// magnitude (logarithmic) to the largest. A kind of force with neither data nor a range has no
/// bins; equal ends (one value) are widened to [f/2, 2f].
ForceBins forceBins(ForceSamples const& samples, ForcePdfSettings const& settings);

/// The strongest force of one kind in a region, and its pair.
struct StrongestForce {
    bool found = false;
    double f = 0;  ///< [<m> g]; the tensile one is negative
    std::array<GrainId, 2> ids{0, 0};
    double midpointZ = 0;  ///< [m]
};

struct RegionSummary {
    Index contacts = 0, bridges = 0;
    Index compressive = 0, tensile = 0, zeroNormal = 0, normalBinned = 0;
    Index tangentialCarrying = 0, tangentialBinned = 0;
    double meanCompressive = 0, meanTensile = 0, meanTangential = 0;  ///< [<m> g] (0 when none)
    StrongestForce strongestCompressive, strongestTensile, strongestTangential;
};

struct RegionPdf {
    std::vector<PdfBin> normal;      ///< tensile bins (f < 0, ascending) then compressive bins
    std::vector<PdfBin> tangential;  ///< |f_t|
    RegionSummary summary;
};

/// The PDFs and the summary of one region's contacts over `bins`. An empty region gives PDFs of
/// zeros.
RegionPdf regionPdf(std::vector<ContactForce> const& contacts, ForceBins const& bins);

/// The integral of a PDF, sum density_k (upper_k - lower_k): 1, or 0 for an empty region.
double integral(std::vector<PdfBin> const& pdf);

}  // namespace dem::post
