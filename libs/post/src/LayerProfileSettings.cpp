#include "dem/post/LayerProfileSettings.hpp"

#include <ostream>

namespace {

constexpr dem::post::BoundaryCriterion everyCriterion[] = {dem::post::BoundaryCriterion::neighbourRatio,
                                                          dem::post::BoundaryCriterion::plugVelocity,
                                                          dem::post::BoundaryCriterion::shearRate};

/// `prefix` followed by each criterion's name, capitalised: solidFractionNeighbourRatio, ...
std::vector<std::string> everyCriterionNamed(std::string const& prefix) {
    std::vector<std::string> names;
    for (dem::post::BoundaryCriterion const c : everyCriterion) {
        std::string name = dem::post::criterionName(c);
        name[0] = static_cast<char>(name[0] - 'a' + 'A');
        names.push_back(prefix + name);
    }
    return names;
}

}  // namespace

namespace dem::post {

using caseio::Range;

LayerProfileSettings readLayerProfileSettings(caseio::Dictionary const& dict, std::ostream& log) {
    LayerProfileSettings s;
    s.nLayers = static_cast<int>(dict.integerOr("nLayers", s.nLayers, Range::closed(1, 100000)));
    s.threshold = dict.scalarOr("threshold", s.threshold, Range::open(0.0, 1.0));
    s.minVelocityDifference = dict.scalarOr("minVelocityDifference", s.minVelocityDifference, Range::nonNegative());
    s.base = dict.choiceOr("base", "meanTop", {"meanTop", "highestTop"}) == "highestTop" ? BaseSurface::highestTop
                                                                                           : BaseSurface::meanTop;
    s.criterion = *criterionNamed(dict.choiceOr("criterion", "shearRate", {"neighbourRatio", "plugVelocity", "shearRate"}));
    dict.warnUnknown(log);
    return s;
}

std::optional<BoundaryCriterion> criterionNamed(std::string_view name) {
    for (auto const c : {BoundaryCriterion::neighbourRatio, BoundaryCriterion::plugVelocity, BoundaryCriterion::shearRate}) {
        if (name == criterionName(c)) return c;
    }
    return std::nullopt;
}

std::vector<std::string> everyCriterionFractionNames() { return everyCriterionNamed("solidFraction"); }

std::vector<std::string> everyCriterionRegionNames() { return everyCriterionNamed("region"); }

std::vector<Regions> everyCriterionRegions(std::vector<double> const& vx, LayerGrid const& grid,
                                           LayerProfileSettings const& settings, double velocityUnit) {
    std::vector<Regions> regions;
    for (BoundaryCriterion const c : everyCriterion) regions.push_back(findRegions(vx, grid, settings.rule(velocityUnit, c)));
    return regions;
}

std::vector<double> everyCriterionFractions(std::vector<double> const& vx, LayerGrid const& grid,
                                            LayerProfileSettings const& settings, double velocityUnit) {
    std::vector<double> fractions;
    for (Regions const& r : everyCriterionRegions(vx, grid, settings, velocityUnit)) fractions.push_back(r.solidFraction);
    return fractions;
}

}  // namespace dem::post
