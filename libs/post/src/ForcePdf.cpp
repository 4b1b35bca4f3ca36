#include "dem/post/ForcePdf.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

namespace dem::post {

namespace {

/// The positive magnitudes of one kind of force over both regions.
template <class Pick>
std::vector<double> magnitudes(ForceSamples const& s, Pick pick) {
    std::vector<double> out;
    for (auto const* region : {&s.solid, &s.fluid}) {
        for (auto const& c : *region) {
            double const m = pick(c);
            if (m > 0.0) out.push_back(m);
        }
    }
    return out;
}

/// Edges over [lo, hi], the ends given or taken from the data (see forceBins).
std::vector<double> edgesFor(std::vector<double> const& data, std::optional<double> lo, std::optional<double> hi,
                             int bins, Binning binning) {
    if (hi && *hi <= 0.0) return {};  // a range that excludes this kind (normalRange (0 x))
    if (data.empty() && !hi) return {};
    auto const [smallest, largest] =
        data.empty() ? std::pair{std::numeric_limits<double>::quiet_NaN(), 0.0}
                     : std::pair{*std::min_element(data.begin(), data.end()), *std::max_element(data.begin(), data.end())};
    double top = hi ? *hi : largest;
    double bottom = binning == Binning::linear ? lo.value_or(0.0) : lo.value_or(data.empty() ? top / 10.0 : smallest);
    if (!(top > bottom)) {
        if (lo) {
            top = 2.0 * bottom;  // a lower end above every force: everything falls below
        } else {
            bottom = 0.5 * top;  // one value
            top *= 2.0;
            if (binning == Binning::linear) bottom = 0.0;
        }
    }
    return binEdges(bottom, top, bins, binning);
}

std::vector<PdfBin> binsOf(Histogram const& h, Binning binning, bool negate) {
    std::vector<PdfBin> out;
    for (std::size_t k = 0; k < h.counts.size(); ++k) {
        PdfBin b;
        b.lower = h.edges[k];
        b.upper = h.edges[k + 1];
        b.f = binCentre(b.lower, b.upper, binning);
        b.count = h.counts[k];
        if (negate) {
            b.f = -b.f;
            std::swap(b.lower, b.upper);
            b.lower = -b.lower;
            b.upper = -b.upper;
        }
        out.push_back(b);
    }
    if (negate) std::reverse(out.begin(), out.end());
    return out;
}

void normalise(std::vector<PdfBin>& pdf, Index total) {
    for (auto& b : pdf) b.density = total > 0 ? static_cast<double>(b.count) / (static_cast<double>(total) * (b.upper - b.lower)) : 0.0;
}

Index binned(std::vector<PdfBin> const& pdf) {
    Index n = 0;
    for (auto const& b : pdf) n += b.count;
    return n;
}

void consider(StrongestForce& s, double f, ContactForce const& c, bool larger) {
    if (!s.found || (larger ? f > s.f : f < s.f)) s = {true, f, c.ids, c.midpointZ};
}

}  // namespace

ForceBins forceBins(ForceSamples const& samples, ForcePdfSettings const& s) {
    ForceBins b;
    b.binning = s.binning;
    bool const log = s.binning == Binning::logarithmic;
    std::optional<double> const magnitudeLow = log ? s.smallestForce : std::nullopt;
    std::optional<double> tensileHigh;
    if (s.normalMin) tensileHigh = -s.normalMin.value();
    b.tensile = edgesFor(magnitudes(samples, [](ContactForce const& c) { return -c.normal; }), magnitudeLow, tensileHigh,
                         s.bins, s.binning);
    b.compressive = edgesFor(magnitudes(samples, [](ContactForce const& c) { return c.normal; }), magnitudeLow,
                             s.normalMax, s.bins, s.binning);
    std::optional<double> tangentialLow = magnitudeLow;
    if (s.tangentialMin && (*s.tangentialMin > 0.0 || !log)) tangentialLow = *s.tangentialMin;
    b.tangential = edgesFor(magnitudes(samples, [](ContactForce const& c) { return c.tangential; }), tangentialLow,
                            s.tangentialMax, s.bins, s.binning);
    return b;
}

RegionPdf regionPdf(std::vector<ContactForce> const& contacts, ForceBins const& bins) {
    RegionPdf r;
    auto& sum = r.summary;
    std::vector<double> tensile, compressive, tangential;
    double tensileSum = 0.0, compressiveSum = 0.0, tangentialSum = 0.0;
    for (auto const& c : contacts) {
        ++sum.contacts;
        sum.bridges += c.bridge ? 1 : 0;
        if (c.normal > 0.0) {
            compressive.push_back(c.normal);
            compressiveSum += c.normal;
            consider(sum.strongestCompressive, c.normal, c, true);
        } else if (c.normal < 0.0) {
            tensile.push_back(-c.normal);
            tensileSum += c.normal;
            consider(sum.strongestTensile, c.normal, c, false);
        } else {
            ++sum.zeroNormal;
        }
        if (c.tangential > 0.0) {
            tangential.push_back(c.tangential);
            tangentialSum += c.tangential;
            consider(sum.strongestTangential, c.tangential, c, true);
        }
    }
    sum.compressive = static_cast<Index>(compressive.size());
    sum.tensile = static_cast<Index>(tensile.size());
    sum.tangentialCarrying = static_cast<Index>(tangential.size());
    auto const mean = [](double total, Index n) { return n > 0 ? total / static_cast<double>(n) : 0.0; };
    sum.meanCompressive = mean(compressiveSum, sum.compressive);
    sum.meanTensile = mean(tensileSum, sum.tensile);
    sum.meanTangential = mean(tangentialSum, sum.tangentialCarrying);

    if (bins.tensile.size() >= 2) r.normal = binsOf(histogram(tensile, bins.tensile), bins.binning, true);
    if (bins.compressive.size() >= 2) {
        auto const positive = binsOf(histogram(compressive, bins.compressive), bins.binning, false);
        r.normal.insert(r.normal.end(), positive.begin(), positive.end());
    }
    if (bins.tangential.size() >= 2) r.tangential = binsOf(histogram(tangential, bins.tangential), bins.binning, false);
    sum.normalBinned = binned(r.normal);
    sum.tangentialBinned = binned(r.tangential);
    normalise(r.normal, sum.normalBinned);
    normalise(r.tangential, sum.tangentialBinned);
    return r;
}

double integral(std::vector<PdfBin> const& pdf) {
    double total = 0.0;
    for (auto const& b : pdf) total += b.density * (b.upper - b.lower);
    return total;
}

}  // namespace dem::post
