#include "dem/post/TimeSeries.hpp"

#include <algorithm>
#include <cmath>

namespace dem::post {

std::vector<std::string> boundarySeriesColumns() {
    std::vector<std::string> columns{"time",          "baseZ",         "surfaceZ",           "flowHeight",  "boundaryZ",
                                     "boundaryHeightByD", "solidFraction", "surfaceVelocityNorm", "normalizedKE", "flowHeightByD"};
    for (std::string const& name : everyCriterionFractionNames()) columns.push_back(name);
    return columns;
}

std::vector<double> boundarySeriesRow(FrameProfile const& f, LayerProfileSettings const& settings) {
    std::vector<double> row{f.time,
            f.extent.baseZ,
            f.extent.surfaceZ,
            f.extent.height(),
            f.regions.boundaryZ,
            (f.regions.boundaryZ - f.extent.baseZ) / f.means.meanDiameter,
            f.regions.solidFraction,
            f.surfaceVelocityNorm(),
            f.normalizedKE,
            f.extent.height() / f.means.meanDiameter};
    for (double const fraction : everyCriterionFractions(f.vx(), f.grid, settings, f.velocityUnit)) row.push_back(fraction);
    return row;
}

std::vector<std::string> kineticEnergyColumns() { return {"time", "normalizedKE", "kineticEnergy"}; }

std::vector<std::vector<double>> kineticEnergyRows(PlainTable const& energy, double from, double to) {
    std::size_t const t = energy.column("time"), ke = energy.column("normalizedKE"), e = energy.column("kineticEnergy");
    double const slack = 1e-9 * std::max(std::abs(from), std::abs(to));
    std::vector<std::vector<double>> rows;
    for (auto const& row : energy.rows) {
        if (row[t] < from - slack || row[t] > to + slack) continue;
        rows.push_back({row[t], row[ke], row[e]});
    }
    return rows;
}

}  // namespace dem::post
