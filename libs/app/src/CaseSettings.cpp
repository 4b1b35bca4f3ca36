#include "dem/app/CaseSettings.hpp"

#include "dem/app/ContactLawSelection.hpp"

#include "dem/caseio/InputError.hpp"

#include <cmath>
#include <cstdio>
#include <numbers>
#include <ostream>
#include <string>
#include <string_view>
#include <utility>

namespace dem::app {

using caseio::Dictionary;
using caseio::InputError;
using caseio::Range;

double CapillaryProperties::ruptureDistance() const {
    return (1.0 + 0.5 * contactAngle) * std::cbrt(bridgeVolume);
}

double GranularProperties::stiffnessAt(double radius) const {
    if (!hertz()) return normalStiffness;
    return makePart(std::type_identity<contact::HertzSpringDashpot>{}, *this).tangentStiffness(radius, radius, 0.01 * radius);
}

double GranularProperties::dampingAt(double radius) const {
    if (!hertz()) return normalDamping;
    return makePart(std::type_identity<contact::HertzSpringDashpot>{}, *this).dampingAt(radius, radius, 0.01 * radius);
}

GranularProperties readGranularProperties(caseio::CaseDirectory const& run, std::ostream& log) {
    Dictionary const d = run.constantDict("granularProperties");
    GranularProperties g;
    g.density = d.scalar("rho", Range::positive());
    g.normalModel = d.choiceOr("normalModel", "linear", registeredNames(normalModels));
    g.tangentialModel = d.choiceOr("tangentialModel", "linear", registeredNames(tangentialModels));
    if (g.tangentialModel == "mindlin" && !g.hertz()) {
        throw d.errorAt("tangentialModel", "'tangentialModel mindlin' needs 'normalModel hertz' (its stiffness 8 G* sqrt(R* h) is that "
                                           "of a Hertz contact); valid with normalModel linear: linear");
    }
    g.friction = d.scalar("mu", Range::nonNegative());
    // The keywords of the parts not in force are read if given (a typo is still an error) and named as ignored.
    std::string ignored;
    auto const unused = [&](char const* key) {
        if (d.found(key)) ignored += (ignored.empty() ? "" : ", ") + std::string(key);
    };
    if (g.hertz()) {
        g.youngModulus = d.scalar("youngModulus", Range::positive());
        g.poissonRatio = d.scalar("poissonRatio", Range::closedOpen(0.0, 0.5));
        g.restitution = d.scalar("restitution", Range::openClosed(0.0, 1.0));
        g.dampingRatio = contact::HertzSpringDashpot::dampingRatioFor(g.restitution);
        for (char const* key : {"kn", "gammaN"}) unused(key);
    } else {
        g.normalStiffness = d.scalar("kn", Range::positive());
        g.normalDamping = d.scalar("gammaN", Range::nonNegative());
        for (char const* key : {"youngModulus", "poissonRatio", "restitution"}) unused(key);  // mindlin needs hertz
    }
    if (g.tangentialModel == "linear") {
        g.tangentialStiffness = d.scalar("kt", Range::nonNegative());
        g.tangentialDamping = d.scalar("gammaT", Range::nonNegative());
        if (g.tangentialStiffness == 0.0 && g.friction > 0.0 && g.tangentialDamping == 0.0) {
            throw d.errorAt("kt", "'kt' and 'gammaT' are both 0 with mu > 0: the tangential force would vanish; set mu 0 for frictionless grains");
        }
    } else {
        for (char const* key : {"kt", "gammaT"}) unused(key);
    }
    g.rollingModel = d.choiceOr("rollingModel", "none", registeredNames(rollingModels));
    if (g.rollingModel == "none") unused("rollingFriction");
    else g.rollingFriction = d.scalar("rollingFriction", Range::positive());
    if (!ignored.empty()) {
        log << d.name() << ": normalModel " << g.normalModel << ", tangentialModel " << g.tangentialModel << ", rollingModel "
            << g.rollingModel << ": ignoring " << ignored << "\n";
    }
    d.warnUnknown(log);
    return g;
}

CapillaryProperties readCapillaryProperties(caseio::CaseDirectory const& run, double meanDiameter, std::ostream& log) {
    Dictionary const d = run.constantDict("capillaryProperties");
    CapillaryProperties c;
    c.model = d.choice("model", registeredNames(capillaryModels));
    if (!c.wet()) {
        // A dry scene keeps the wet keywords of the case it was copied from (switching `model`
        // back makes it wet again), but says that they do nothing.
        std::string ignored;
        for (char const* key : {"cohesionStress", "surfaceTension", "contactAngle", "bridgeVolume", "viscosity",
                                "roughness", "lambdaFactor"}) {
            if (d.found(key)) ignored += (ignored.empty() ? "" : ", ") + std::string(key);
        }
        if (!ignored.empty()) {
            log << d.name() << ": model none (dry, no liquid bridges): ignoring " << ignored << "\n";
        }
        d.warnUnknown(log);
        return c;
    }
    c.contactAngle = d.scalarOr("contactAngle", 0.0, Range::closedOpen(0.0, 90.0)) * std::numbers::pi / 180.0;
    bool const byStress = d.found("cohesionStress");
    bool const byTension = d.found("surfaceTension");
    if (byStress && byTension) {
        throw d.errorAt("surfaceTension", "give either 'cohesionStress' or 'surfaceTension', not both");
    }
    if (byStress) {
        c.kappa = d.scalar("cohesionStress", Range::nonNegative()) * meanDiameter;  // kappa = sigma_c <d>
    } else if (byTension) {
        c.kappa = 2.0 * std::numbers::pi * d.scalar("surfaceTension", Range::nonNegative()) * std::cos(c.contactAngle);
    } else {
        throw InputError(d.name() + ": missing keyword 'cohesionStress' (Pa; kappa = sigma_c <d>) or 'surfaceTension' (N/m; kappa = 2 pi gamma_s cos theta)");
    }
    double const fallbackVolume = std::pow(0.1 * meanDiameter, 3);
    c.bridgeVolume = d.scalarOr("bridgeVolume", fallbackVolume, Range::positive());
    if (c.bridgeVolume > std::pow(meanDiameter, 3)) {
        char cube[32];
        std::snprintf(cube, sizeof cube, "%.4g", std::pow(meanDiameter, 3));
        throw d.errorAt("bridgeVolume", "'bridgeVolume' " + d.valueText("bridgeVolume") + " m^3 is more than a cube of the mean diameter (" +
                                            cube + " m^3): the liquid bridge law holds for pendular bridges, far smaller than the grains");
    }
    c.viscosity = d.scalarOr("viscosity", 0.0, Range::nonNegative());
    c.roughness = d.scalarOr("roughness", 1e-3 * meanDiameter, Range::positive());
    if (c.model == "richefeu") {
        c.lambdaFactor = d.scalarOr("lambdaFactor", 0.9, Range::positive());
    } else if (d.found("lambdaFactor")) {
        log << d.name() << ": model " << c.model << ": ignoring lambdaFactor (the decay length of model richefeu)\n";
    }
    d.warnUnknown(log);
    return c;
}

GravitySettings readGravity(caseio::CaseDirectory const& run, std::ostream& log) {
    Dictionary const d = run.constantDict("gravity");
    GravitySettings g;
    g.magnitude = d.scalar("g", Range::nonNegative());
    g.inclination = d.scalarOr("inclination", 0.0, Range::closedOpen(0.0, 90.0));
    d.warnUnknown(log);
    return g;
}

ControlSettings readControl(caseio::CaseDirectory const& run, std::ostream& log) {
    Dictionary const d = run.systemDict("controlDict");
    ControlSettings c;
    c.startFrom = d.choiceOr("startFrom", "latestTime", {"latestTime", "startTime"});
    c.startTime = d.scalarOr("startTime", 0.0, Range::nonNegative());
    c.endTime = d.scalar("endTime", Range::nonNegative());
    c.deltaT = d.scalar("deltaT", Range::positive());
    if (c.deltaT > c.endTime) {
        throw d.errorAt("deltaT", "'deltaT' " + d.valueText("deltaT") + " s is longer than endTime " + d.valueText("endTime") +
                                      " s: the run would not make one step");
    }
    c.writeControl = d.choiceOr("writeControl", "runTime", {"runTime", "timeStep"});
    c.writeInterval = d.scalar("writeInterval", Range::positive());
    if (c.writeControl == "timeStep" && c.writeInterval != std::floor(c.writeInterval)) {
        throw d.errorAt("writeInterval", "'writeInterval' must be a whole number of steps with writeControl timeStep");
    }
    c.binary = d.choiceOr("writeFormat", "binary", {"binary", "ascii"}) == "binary";
    c.writeContacts = d.booleanOr("writeContacts", true);
    c.timePrecision = static_cast<int>(d.integerOr("timePrecision", 6, Range::closed(1, 17)));
    c.dampingVelocity = d.choiceOr("dampingVelocity", "predicted", {"predicted", "lagged"}) == "lagged"
                            ? integrate::DampingVelocity::lagged
                            : integrate::DampingVelocity::predicted;
    // Beyond a few diameters the list holds most pairs of the sample (its memory grows as N^2).
    c.skinFactor = d.scalarOr("skin", 0.1, Range::openClosed(0.0, 10.0));
    c.energyInterval = d.scalarOr("energyInterval", 0.0, Range::nonNegative());
    c.progressInterval = d.scalarOr("progressInterval", 5.0, Range::nonNegative());
    c.maxOverlap = d.scalarOr("maxOverlap", 0.05, Range::positive());
    c.maxStepTravel = d.scalarOr("maxStepTravel", 0.02, Range::positive());
    // Counted in steps: beyond 1e15 steps an interval is no schedule (and overflows the count).
    for (auto [key, interval] : {std::pair{"writeInterval", c.writeInterval}, std::pair{"energyInterval", c.energyInterval}}) {
        double const steps = c.writeControl == "timeStep" && std::string_view(key) == "writeInterval" ? interval : interval / c.deltaT;
        if (steps > 1e15) {
            throw d.errorAt(key, "'" + std::string(key) + "' " + d.valueText(key) + " is " + std::to_string(steps) +
                                     " steps (at most 1e15); check its units");
        }
    }
    c.maxEnergyGain = d.scalarOr("maxEnergyGain", 2.0, Range::nonNegative());
    c.threads = static_cast<int>(d.integerOr("threads", 0, Range::closed(0, 1024)));
    c.sortGrains = d.booleanOr("sortGrains", true);
    d.warnUnknown(log, {"application"});
    return c;
}

Box readDomain(caseio::CaseDirectory const& run, std::ostream& log) {
    Dictionary const d = run.constantDict("domain");
    auto const period = d.scalarList("period");
    if (period.size() != 2) {
        throw d.errorAt("period", "'period' needs 2 lengths (x y), found " + std::to_string(period.size()));
    }
    for (double const l : period) {
        if (!(l >= 0.0) || !std::isfinite(l)) {
            throw d.errorAt("period", "'period' lengths must be >= 0 (0 = open), found " + d.valueText("period"));
        }
    }
    d.warnUnknown(log);
    return Box{period[0], period[1]};
}

AnalysisCase readAnalysisCase(caseio::CaseDirectory const& run, std::string const& application,
                              std::string const& whyGravity, std::ostream& log) {
    AnalysisCase c;
    c.box = readDomain(run, log);
    c.gravity = readGravity(run, log).magnitude;
    if (!(c.gravity > 0.0)) {
        throw InputError("constant/gravity: 'g' must be > 0 for " + application + " (" + whyGravity + ")");
    }
    c.density = readGranularProperties(run, log).density;
    return c;
}

void writeDomain(caseio::CaseDirectory const& run, Box const& box) {
    Dictionary d("constant/domain");
    d.set("period", std::vector<double>{box.periodX, box.periodY});
    d.write(run.constantDir() / "domain", "domain", "constant");
}

}  // namespace dem::app
