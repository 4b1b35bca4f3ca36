#include "dem/app/StabilityReport.hpp"

#include "dem/app/ContactLawSelection.hpp"
#include "dem/contact/CollisionTime.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <cstdio>
#include <limits>
#include <numbers>
#include <ostream>

namespace dem::app {

namespace {

std::string format(char const* fmt, double a, double b = 0.0) {
    char buffer[256];
    std::snprintf(buffer, sizeof buffer, fmt, a, b);
    return buffer;
}

}  // namespace

StabilityReport reportStability(ParticleArrays const& p, GranularProperties const& g, CapillaryProperties const& c,
                                double dt, std::ostream& log, double safeFraction, double maxOverlap) {
    StabilityReport report;
    // The extreme grains: the lightest and heaviest mobile ones, and whether fixed ones exist.
    Index small = -1, large = -1, fixedGrain = -1;
    for (Index i = 0; i < p.size(); ++i) {
        if (p.fixed[static_cast<std::size_t>(i)] != 0) {
            if (fixedGrain < 0) fixedGrain = i;
            continue;
        }
        if (small < 0 || p.mass[i] < p.mass[small]) small = i;
        if (large < 0 || p.mass[i] > p.mass[large]) large = i;
    }
    if (small < 0) return report;

    struct Candidate {
        std::string name;
        double mass;
        double radiusI, radiusJ;
        double inverseInertia;  ///< 1/I_i + 1/I_j [1/(kg m^2)], for the rolling spring
    };
    std::vector<Candidate> candidates;
    double const ms = p.mass[small], ml = p.mass[large];
    double const rs = p.radius[small], rl = p.radius[large];
    double const is = p.invInertia[small], il = p.invInertia[large];
    auto mm = [](double r) { return 2e3 * r; };
    candidates.push_back({format("small-small (%.3g mm)", mm(rs)), ms / 2, rs, rs, 2.0 * is});
    if (large != small && p.mass[large] > p.mass[small] * (1 + 1e-9)) {
        candidates.push_back({format("small-large (%.3g, %.3g mm)", mm(rs), mm(rl)), ms * ml / (ms + ml), rs, rl, is + il});
        candidates.push_back({format("large-large (%.3g mm)", mm(rl)), ml / 2, rl, rl, 2.0 * il});
    }
    if (fixedGrain >= 0) {
        double const rf = p.radius[fixedGrain];
        candidates.push_back({format("small on fixed (%.3g on %.3g mm)", mm(rs), mm(rf)), ms, rs, rf, is});
    }
    bool const rolling = g.rollingModel != "none";
    std::string rollingLine;

    report.smallestContactTime = std::numeric_limits<double>::infinity();
    report.bindingLimit = std::numeric_limits<double>::infinity();
    std::string bindingPair, bindingName;
    log << "Collision times and explicit stability limits (docs/physics.md 4.1 and 6.1), dt = " << dt << " s:\n";
    char line[512];
    std::snprintf(line, sizeof line, "  %-34s %10s %8s %8s %10s %10s %10s %10s %10s %8s\n", "pair", "t_c [s]", "e", "dt/t_c",
                  "spring", "normal", "dashpot", "tangent", "lubric.", "worst");
    log << line;
    auto const hertz = makePart(std::type_identity<contact::HertzSpringDashpot>{}, g);
    auto const mindlin = makePart(std::type_identity<contact::MindlinSpringDashpot>{}, g);
    if (g.hertz()) {
        log << "Hertz contacts (E = " << g.youngModulus << " Pa, nu = " << g.poissonRatio << ", e = " << g.restitution
            << ", damping ratio " << hertz.dampingRatio << "), tangential " << g.tangentialModel
            << ": limits at the largest accepted overlap, " << maxOverlap << " of the smaller radius\n";
    }
    for (auto const& cand : candidates) {
        // A Hertz pair as the linear spring-dashpot of its stiffness and damping at the largest
        // accepted overlap h (the stiffest it gets); its collision time at the speed that reaches h.
        double kn = g.normalStiffness, gammaN = g.normalDamping, kt = g.tangentialStiffness, gammaT = g.tangentialDamping;
        auto collision = contact::LinearCollision::of(kn, gammaN, cand.mass);
        if (g.hertz()) {
            double const h = maxOverlap * std::min(cand.radiusI, cand.radiusJ);
            auto const constants = hertz.constants(cand.radiusI, cand.radiusJ);
            kn = hertz.tangentStiffness(cand.radiusI, cand.radiusJ, h);
            gammaN = hertz.dampingAt(cand.radiusI, cand.radiusJ, h);
            if (g.tangentialModel == "mindlin") {
                kt = mindlin.stiffnessAt(cand.radiusI, cand.radiusJ, h);
                gammaT = mindlin.dampingAt(cand.radiusI, cand.radiusJ, h);
            }
            // The undamped collision reaching h: m* v^2 / 2 = (2/5) k_H h^(5/2); t_c = 2.87 (m*^2 / (R* E*^2 v))^(1/5).
            double const speed = std::sqrt(0.8 * constants[0] * std::pow(h, 2.5) / cand.mass);
            double const reduced = contact::reducedRadius(cand.radiusI, cand.radiusJ);
            collision.contactTimeClamped =
                2.868 * std::pow(cand.mass * cand.mass / (reduced * hertz.effectiveModulus * hertz.effectiveModulus * speed), 0.2);
            collision.restitutionClamped = g.restitution;
        }
        double lubrication = 0.0;
        if (c.wet() && c.viscosity > 0.0) {
            lubrication = 1.5 * std::numbers::pi * cand.radiusI * cand.radiusJ * c.viscosity / c.roughness;
        }
        auto const limits = contact::StabilityLimits::of(kn, gammaN, kt, gammaT, cand.mass, lubrication);
        // The rolling spring k_r = k_t R*^2 on the two grains' rotations, undamped: 2 / omega_r,
        // omega_r^2 = k_r (1/I_i + 1/I_j) (docs/physics.md 3.4).
        double rollingLimit = std::numeric_limits<double>::infinity();
        if (rolling) {
            double const reduced = contact::reducedRadius(cand.radiusI, cand.radiusJ);
            rollingLimit = 2.0 / std::sqrt(kt * reduced * reduced * cand.inverseInertia);
            rollingLine += format(" %.3f", dt / rollingLimit) + " (" + cand.name + ")";
        }
        double const limitValues[6] = {limits.undampedSpring, limits.dampedNormal, limits.normalDashpot, limits.tangential,
                                       limits.lubrication, rollingLimit};
        char const* limitNames[6] = {"undamped spring 2/omega0", "damped normal spring-dashpot", "normal dashpot 2m/gammaN",
                                     "tangential spring-dashpot with rotation", "bridge lubrication at contact",
                                     "rolling spring 2/omega_r"};
        int worst = 0;
        for (int k = 1; k < 6; ++k) {
            if (limitValues[k] < limitValues[worst]) worst = k;
        }
        PairStability ps{cand.name, cand.mass, collision.contactTimeClamped, collision.restitutionClamped,
                         limitValues[worst], limitNames[worst]};
        report.pairs.push_back(ps);
        if (std::isfinite(collision.contactTimeClamped)) {
            report.smallestContactTime = std::min(report.smallestContactTime, collision.contactTimeClamped);
        }
        if (limitValues[worst] < report.bindingLimit) {
            report.bindingLimit = limitValues[worst];
            bindingPair = cand.name;
            bindingName = limitNames[worst];
        }
        auto ratio = [&](double limit) { return std::isfinite(limit) ? dt / limit : 0.0; };
        // An overdamped pair never rebounds: it has no collision time or restitution (not nan).
        bool const rebounds = std::isfinite(collision.contactTimeClamped);
        std::snprintf(line, sizeof line, "  %-34s %10s %8s %8s %10.3f %10.3f %10.3f %10.3f %10.3f %8.3f\n", cand.name.c_str(),
                      rebounds ? format("%.4g", collision.contactTimeClamped).c_str() : "overdamped",
                      rebounds ? format("%.4f", collision.restitutionClamped).c_str() : "0",
                      rebounds ? format("%.4f", dt / collision.contactTimeClamped).c_str() : "-", ratio(limits.undampedSpring),
                      ratio(limits.dampedNormal), ratio(limits.normalDashpot), ratio(limits.tangential),
                      ratio(limits.lubrication), dt / limitValues[worst]);
        log << line;
    }
    log << "  (columns spring..lubric.: dt over each limit; a ratio above 1 is unstable)\n";
    if (rolling) {
        log << "Rolling resistance " << g.rollingModel << " (mu_r = " << g.rollingFriction
            << ", k_r = k_t R*^2): dt over the rolling spring's limit 2/omega_r:" << rollingLine << "\n";
    }
    if (std::isfinite(report.smallestContactTime)) {
        std::snprintf(line, sizeof line,
                      "Smallest collision time %.4g s: dt/t_c = %.4f (%.1f steps per contact); binding limit %.4g s, dt at %.3f of it\n",
                      report.smallestContactTime, dt / report.smallestContactTime, report.smallestContactTime / dt,
                      report.bindingLimit, dt / report.bindingLimit);
    } else {
        std::snprintf(line, sizeof line,
                      "No collision time: every pair is overdamped (gammaN >= 2 sqrt(kn m*)), no contact rebounds; binding "
                      "limit %.4g s, dt at %.3f of it\n",
                      report.bindingLimit, dt / report.bindingLimit);
    }
    log << line;
    report.safe = dt <= safeFraction * report.bindingLimit;
    if (!report.safe) {
        std::snprintf(line, sizeof line,
                      "Warning: deltaT = %.4g s is beyond %.2f of the binding stability limit %.4g s (%s, %s);"
                      " several simultaneous contacts lower the real limit by up to sqrt(2): reduce deltaT to at most %.3g s\n",
                      dt, safeFraction, report.bindingLimit, bindingName.c_str(), bindingPair.c_str(),
                      safeFraction * report.bindingLimit);
        log << line;
    }
    if (std::isfinite(report.smallestContactTime) && report.smallestContactTime / dt < 10.0) {
        std::snprintf(line, sizeof line, "Warning: only %.1f steps per contact; at least 20 resolve a collision well (docs/physics.md 6.1)\n",
                      report.smallestContactTime / dt);
        log << line;
    }
    return report;
}

}  // namespace dem::app
