#include "dem/post/BagnoldOutput.hpp"

#include <algorithm>

namespace dem::post {

BagnoldFit fitBagnold(FrameProfile const& f, double exclusion) {
    double const d = f.means.meanDiameter, u = f.velocityUnit;
    std::vector<double> z, v;
    for (int k = 0; k < f.grid.count; ++k) {
        z.push_back((f.grid.centre(k) - f.extent.baseZ) / d);
        v.push_back(f.layers[static_cast<std::size_t>(k)].velocity.x() / u);
    }
    return fitBagnold(z, v, f.extent.height() / d, exclusion);
}

BagnoldFit fitBagnold(ProfileAverage const& a, double exclusion) {
    std::vector<double> z, v;
    for (auto const& layer : a.layers) {
        z.push_back(layer.zByD.mean);
        v.push_back(layer.vxNorm.mean);
    }
    return fitBagnold(z, v, a.flowHeight.mean / a.means.meanDiameter, exclusion);
}

caseio::Dictionary bagnoldFitDictionary(BagnoldFit const& f) {
    caseio::Dictionary d("bagnoldFit");
    d.set("flowHeightByD", f.flowHeight);
    d.set("exclusionByD", f.exclusion);
    d.set("zFromByD", f.zFrom);
    d.set("zToByD", f.zTo);
    d.set("points", f.points);
    d.set("amplitude", f.amplitude);
    d.set("amplitudeError", f.amplitudeError);
    d.set("amplitudeRms", f.amplitudeRms);
    d.set("exponent", f.exponent);
    d.set("exponentError", f.exponentError);
    d.set("surfaceVelocity", f.surfaceVelocity);
    d.set("surfaceVelocityError", f.surfaceVelocityError);
    d.set("coefficient", f.coefficient);
    d.set("coefficientError", f.coefficientError);
    d.set("baseVelocity", f.baseVelocity());
    d.set("rms", f.rms);
    return d;
}

std::vector<std::string> bagnoldCurveColumns() { return {"zByD", "fixedExponent", "freeExponent"}; }

std::vector<std::vector<double>> bagnoldCurveRows(BagnoldFit const& f, int samples) {
    std::vector<std::vector<double>> rows;
    samples = std::max(samples, 2);
    for (int i = 0; i < samples; ++i) {
        double const z = f.zFrom + (f.zTo - f.zFrom) * i / (samples - 1);
        rows.push_back({z, f.fixedAt(z), f.freeAt(z)});
    }
    return rows;
}

}  // namespace dem::post
