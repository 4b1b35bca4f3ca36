#include "dem/post/BagnoldFit.hpp"

#include <Eigen/Dense>

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace dem::post {

namespace {

/// (H - z)^n and its derivative in n, (H - z)^n ln(H - z), which vanishes with H - z.
double depthPower(double depth, double n) { return depth > 0 ? std::pow(depth, n) : 0.0; }
double depthPowerLog(double depth, double n) { return depth > 0 ? std::pow(depth, n) * std::log(depth) : 0.0; }

struct Points {
    std::vector<double> depth;  ///< H - z
    std::vector<double> v;
};

/// For a fixed n, vs and C by least squares on v = vs - C depth^n; returns the residual sum of squares.
struct LinearPart {
    double vs = 0, c = 0, rss = 0;
};

LinearPart solveLinear(Points const& p, double n) {
    // Basis 1 and -depth^n; the normal equations of two unknowns.
    double s11 = 0, s12 = 0, s22 = 0, b1 = 0, b2 = 0;
    for (std::size_t k = 0; k < p.v.size(); ++k) {
        double const f = -depthPower(p.depth[k], n);
        s11 += 1;
        s12 += f;
        s22 += f * f;
        b1 += p.v[k];
        b2 += f * p.v[k];
    }
    LinearPart out;
    double const det = s11 * s22 - s12 * s12;
    if (!(std::abs(det) > 0)) {
        out.rss = HUGE_VAL;
        return out;
    }
    out.vs = (b1 * s22 - b2 * s12) / det;
    out.c = (s11 * b2 - s12 * b1) / det;
    for (std::size_t k = 0; k < p.v.size(); ++k) {
        double const r = p.v[k] - (out.vs - out.c * depthPower(p.depth[k], n));
        out.rss += r * r;
    }
    return out;
}

double residualSum(Points const& p, double vs, double c, double n) {
    double rss = 0;
    for (std::size_t k = 0; k < p.v.size(); ++k) {
        double const r = p.v[k] - (vs - c * depthPower(p.depth[k], n));
        rss += r * r;
    }
    return rss;
}

/// n minimising the residual: a log-spaced scan over [0.05, 20], then golden section around the best.
double bestExponent(Points const& p) {
    double const lo = std::log(0.05), hi = std::log(20.0);
    int const steps = 400;
    int best = 0;
    double bestRss = HUGE_VAL;
    for (int i = 0; i <= steps; ++i) {
        double const rss = solveLinear(p, std::exp(lo + (hi - lo) * i / steps)).rss;
        if (rss < bestRss) {
            bestRss = rss;
            best = i;
        }
    }
    double a = lo + (hi - lo) * std::max(best - 1, 0) / steps, b = lo + (hi - lo) * std::min(best + 1, steps) / steps;
    double const ratio = (std::sqrt(5.0) - 1) / 2;
    double x1 = b - ratio * (b - a), x2 = a + ratio * (b - a);
    double f1 = solveLinear(p, std::exp(x1)).rss, f2 = solveLinear(p, std::exp(x2)).rss;
    for (int i = 0; i < 200 && b - a > 1e-14; ++i) {
        if (f1 < f2) {
            b = x2;
            x2 = x1;
            f2 = f1;
            x1 = b - ratio * (b - a);
            f1 = solveLinear(p, std::exp(x1)).rss;
        } else {
            a = x1;
            x1 = x2;
            f1 = f2;
            x2 = a + ratio * (b - a);
            f2 = solveLinear(p, std::exp(x2)).rss;
        }
    }
    return std::exp((a + b) / 2);
}

/// The Jacobian of the model vs - C depth^n in (vs, C, n).
Eigen::MatrixXd jacobian(Points const& p, double c, double n) {
    Eigen::MatrixXd j(static_cast<Eigen::Index>(p.v.size()), 3);
    for (std::size_t k = 0; k < p.v.size(); ++k) {
        auto const r = static_cast<Eigen::Index>(k);
        j(r, 0) = 1;
        j(r, 1) = -depthPower(p.depth[k], n);
        j(r, 2) = -c * depthPowerLog(p.depth[k], n);
    }
    return j;
}

}  // namespace

double BagnoldFit::baseVelocity() const { return surfaceVelocity - coefficient * std::pow(flowHeight, exponent); }

double BagnoldFit::fixedAt(double z) const {
    return amplitude * (std::pow(flowHeight, 1.5) - depthPower(flowHeight - z, 1.5));
}

double BagnoldFit::freeAt(double z) const { return surfaceVelocity - coefficient * depthPower(flowHeight - z, exponent); }

BagnoldFit fitBagnold(std::vector<double> const& z, std::vector<double> const& v, double flowHeight, double exclusion) {
    if (z.size() != v.size()) throw std::invalid_argument("the Bagnold fit needs as many heights as velocities");
    if (!(flowHeight > 0) || !std::isfinite(flowHeight)) throw std::invalid_argument("the flow height must be > 0");
    if (!(exclusion >= 0) || !std::isfinite(exclusion)) throw std::invalid_argument("the exclusion must be >= 0");
    if (flowHeight <= 2.0 * exclusion) {
        std::ostringstream m;
        m << "the flow is " << flowHeight << " <d> high: an exclusion of " << exclusion
          << " <d> at the base and at the surface leaves nothing to fit (a smaller exclusion, or a deeper flow)";
        throw std::invalid_argument(m.str());
    }
    BagnoldFit fit;
    fit.flowHeight = flowHeight;
    fit.exclusion = exclusion;
    Points p;
    fit.zFrom = HUGE_VAL;
    fit.zTo = -HUGE_VAL;
    for (std::size_t k = 0; k < z.size(); ++k) {
        if (z[k] < exclusion || z[k] > flowHeight - exclusion) continue;
        if (!std::isfinite(z[k]) || !std::isfinite(v[k])) {
            throw std::invalid_argument("the Bagnold fit met a value that is not a number at z = " + std::to_string(z[k]));
        }
        p.depth.push_back(flowHeight - z[k]);
        p.v.push_back(v[k]);
        fit.zFrom = std::min(fit.zFrom, z[k]);
        fit.zTo = std::max(fit.zTo, z[k]);
    }
    fit.points = static_cast<int>(p.v.size());
    if (fit.points < 4) {
        std::ostringstream m;
        m << "the Bagnold fit needs 4 points or more between " << exclusion << " and " << flowHeight - exclusion
          << " <d> above the base; found " << fit.points << " (more layers, or a smaller exclusion)";
        throw std::invalid_argument(m.str());
    }
    auto const n = static_cast<double>(fit.points);

    // Fixed exponent: A = sum(f v) / sum(f^2), f = H^1.5 - (H - z)^1.5.
    double ff = 0, fv = 0;
    for (std::size_t k = 0; k < p.v.size(); ++k) {
        double const f = std::pow(flowHeight, 1.5) - depthPower(p.depth[k], 1.5);
        ff += f * f;
        fv += f * p.v[k];
    }
    fit.amplitude = fv / ff;
    double rss = 0;
    for (std::size_t k = 0; k < p.v.size(); ++k) {
        double const r = p.v[k] - fit.amplitude * (std::pow(flowHeight, 1.5) - depthPower(p.depth[k], 1.5));
        rss += r * r;
    }
    fit.amplitudeRms = std::sqrt(rss / n);
    fit.amplitudeError = std::sqrt(rss / (n - 1) / ff);

    // Free exponent: the scan and golden section over n, then Gauss-Newton on (vs, C, n).
    double exponent = bestExponent(p);
    LinearPart lin = solveLinear(p, exponent);
    Eigen::Vector3d x(lin.vs, lin.c, exponent);
    double best = lin.rss;
    for (int iteration = 0; iteration < 20 && best > 0; ++iteration) {
        Eigen::MatrixXd const j = jacobian(p, x(1), x(2));
        Eigen::VectorXd r(static_cast<Eigen::Index>(p.v.size()));
        for (std::size_t k = 0; k < p.v.size(); ++k) {
            r(static_cast<Eigen::Index>(k)) = p.v[k] - (x(0) - x(1) * depthPower(p.depth[k], x(2)));
        }
        Eigen::Vector3d const step = j.colPivHouseholderQr().solve(r);
        Eigen::Vector3d const trial = x + step;
        double const trialRss = residualSum(p, trial(0), trial(1), trial(2));
        if (!(trialRss < best)) break;
        x = trial;
        best = trialRss;
    }
    fit.surfaceVelocity = x(0);
    fit.coefficient = x(1);
    fit.exponent = x(2);
    fit.rms = std::sqrt(best / n);
    Eigen::MatrixXd const j = jacobian(p, x(1), x(2));
    Eigen::Matrix3d const normal = j.transpose() * j;
    Eigen::Matrix3d const covariance = (best / (n - 3)) * normal.inverse();
    auto const error = [&](int i) {
        double const c = covariance(i, i);
        return std::isfinite(c) && c > 0 ? std::sqrt(c) : (best == 0 ? 0.0 : std::nan(""));
    };
    fit.surfaceVelocityError = error(0);
    fit.coefficientError = error(1);
    fit.exponentError = error(2);
    return fit;
}

}  // namespace dem::post
