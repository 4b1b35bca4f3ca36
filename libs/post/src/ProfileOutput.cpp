#include "dem/post/ProfileOutput.hpp"

#include <cmath>

namespace dem::post {

namespace {

char const* baseName(BaseSurface base) { return base == BaseSurface::highestTop ? "highestTop" : "meanTop"; }

/// Sets a number, or the word nan where there is none (an empty layer at the surface).
void setNumber(caseio::Dictionary& d, std::string const& key, double value) {
    if (std::isfinite(value)) {
        d.set(key, value);
    } else {
        d.set(key, std::string("nan"));
    }
}

void setSettings(caseio::Dictionary& d, LayerProfileSettings const& s) {
    d.set("nLayers", s.nLayers);
    d.set("threshold", s.threshold);
    d.set("minVelocityDifference", s.minVelocityDifference);
    d.set("base", baseName(s.base));
    d.set("criterion", std::string(criterionName(s.criterion)));
}

void setBoundary(caseio::Dictionary& d, Regions const& r, LayerGrid const& grid, double meanDiameter) {
    d.set("boundaryFound", r.boundaryFound);
    d.set("boundaryLayer", r.firstSolidLayer);
    d.set("boundaryZ", r.boundaryZ);
    d.set("boundaryHeight", r.boundaryZ - grid.bottom);
    d.set("boundaryHeightByD", (r.boundaryZ - grid.bottom) / meanDiameter);
    d.set("solidThickness", grid.top - r.boundaryZ);
    d.set("solidFraction", r.solidFraction);
}

/// The solid-like fraction by each criterion (solidFractionNeighbourRatio, ...PlugVelocity,
/// ...ShearRate), for comparing the readings of the rule on one profile.
void setEveryCriterion(caseio::Dictionary& d, std::vector<double> const& vx, LayerGrid const& grid, LayerProfileSettings const& s,
                       double velocityUnit) {
    std::vector<std::string> const names = everyCriterionFractionNames();
    std::vector<double> const fractions = everyCriterionFractions(vx, grid, s, velocityUnit);
    for (std::size_t k = 0; k < names.size(); ++k) d.set(names[k], fractions[k]);
}

}  // namespace

std::vector<std::string> profileColumns() {
    std::vector<std::string> columns{"z", "zByD", "phi", "vx", "vxNorm", "region", "vy", "vz", "v", "vNorm", "temperature",
                                     "temperatureNorm", "coordination", "mobileGrains", "zLower", "zUpper"};
    for (std::string const& name : everyCriterionRegionNames()) columns.push_back(name);
    return columns;
}

std::vector<std::vector<double>> profileRows(FrameProfile const& f, LayerProfileSettings const& s) {
    std::vector<Regions> const every = everyCriterionRegions(f.vx(), f.grid, s, f.velocityUnit);
    std::vector<std::vector<double>> rows;
    double const d = f.means.meanDiameter, u = f.velocityUnit;
    for (int k = 0; k < f.grid.count; ++k) {
        auto const& layer = f.layers[static_cast<std::size_t>(k)];
        double const z = f.grid.centre(k);
        rows.push_back({z, (z - f.extent.baseZ) / d, layer.packingFraction, layer.velocity.x(), layer.velocity.x() / u,
                        f.regions.isSolid(k) ? 1.0 : 0.0, layer.velocity.y(), layer.velocity.z(), layer.velocity.norm(),
                        layer.velocity.norm() / u, layer.temperature, layer.temperature / (f.gravity * d),
                        layer.coordination, layer.mobileGrains, f.grid.lower(k), f.grid.upper(k)});
        for (Regions const& r : every) rows.back().push_back(r.isSolid(k) ? 1.0 : 0.0);
    }
    return rows;
}

std::vector<std::string> averagedProfileColumns() {
    std::vector<std::string> columns{"z",      "zByD",          "phi",     "vx",       "vxNorm",        "region",
            "zErr",   "zByDErr",       "phiErr",  "vxErr",    "vxNormErr",     "vNorm",
            "vNormErr", "temperatureNorm", "temperatureNormErr", "coordination", "coordinationErr"};
    for (std::string const& name : everyCriterionRegionNames()) columns.push_back(name);
    return columns;
}

std::vector<std::vector<double>> averagedProfileRows(ProfileAverage const& a, LayerProfileSettings const& s) {
    std::vector<Regions> const every = everyCriterionRegions(a.vx(), a.grid, s, a.velocityUnit);
    std::vector<std::vector<double>> rows;
    for (std::size_t k = 0; k < a.layers.size(); ++k) {
        auto const& l = a.layers[k];
        rows.push_back({l.z.mean, l.zByD.mean, l.packingFraction.mean, l.vx.mean, l.vxNorm.mean,
                        a.regions.isSolid(static_cast<int>(k)) ? 1.0 : 0.0, l.z.error, l.zByD.error,
                        l.packingFraction.error, l.vx.error, l.vxNorm.error, l.vNorm.mean, l.vNorm.error,
                        l.temperatureNorm.mean, l.temperatureNorm.error, l.coordination.mean, l.coordination.error});
        for (Regions const& r : every) rows.back().push_back(r.isSolid(static_cast<int>(k)) ? 1.0 : 0.0);
    }
    return rows;
}

caseio::Dictionary regionsDictionary(FrameProfile const& f, LayerProfileSettings const& s) {
    caseio::Dictionary d("regions");
    d.set("time", f.time);
    setSettings(d, s);
    d.set("meanDiameter", f.means.meanDiameter);
    d.set("meanMass", f.means.meanMass);
    d.set("velocityUnit", f.velocityUnit);
    d.set("crossSectionArea", f.section.area());
    d.set("baseZ", f.extent.baseZ);
    d.set("surfaceZ", f.extent.surfaceZ);
    d.set("flowHeight", f.extent.height());
    d.set("flowHeightByD", f.extent.height() / f.means.meanDiameter);
    d.set("bulkPackingFraction", f.extent.bulkPackingFraction);
    setBoundary(d, f.regions, f.grid, f.means.meanDiameter);
    setEveryCriterion(d, f.vx(), f.grid, s, f.velocityUnit);
    setNumber(d, "surfaceVelocity", f.layers.back().velocity.x());
    setNumber(d, "surfaceVelocityNorm", f.surfaceVelocityNorm());
    d.set("normalizedKE", f.normalizedKE);
    return d;
}

caseio::Dictionary averagedRegionsDictionary(ProfileAverage const& a, LayerProfileSettings const& s) {
    caseio::Dictionary d("regions");
    d.set("times", a.times);
    d.set("frames", static_cast<std::int64_t>(a.times.size()));
    setSettings(d, s);
    d.set("meanDiameter", a.means.meanDiameter);
    d.set("velocityUnit", a.velocityUnit);
    d.set("baseZ", a.extent.baseZ);
    d.set("surfaceZ", a.extent.surfaceZ);
    d.set("flowHeight", a.flowHeight.mean);
    setNumber(d, "flowHeightErr", a.flowHeight.error);
    d.set("flowHeightByD", a.flowHeight.mean / a.means.meanDiameter);
    d.set("bulkPackingFraction", a.extent.bulkPackingFraction);
    setBoundary(d, a.regions, a.grid, a.means.meanDiameter);
    setEveryCriterion(d, a.vx(), a.grid, s, a.velocityUnit);
    setNumber(d, "surfaceVelocityNorm", a.surfaceVelocityNorm.mean);
    setNumber(d, "surfaceVelocityNormErr", a.surfaceVelocityNorm.error);
    return d;
}

RegionBounds readRegionBounds(std::filesystem::path const& file, std::string const& displayName) {
    caseio::Dictionary const d = caseio::Dictionary::read(file, displayName);
    return {d.scalar("baseZ"), d.scalar("boundaryZ")};
}

}  // namespace dem::post
