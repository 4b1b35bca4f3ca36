#pragma once
/// \file BagnoldFit.hpp
/// The Bagnold test of a dry chute flow (docs/physics.md 4.7): in steady flow mu(I) = tan(alpha), so
/// the shear rate grows as sqrt(H - z) and the down-slope velocity is
///     v(z) = A [H^(3/2) - (H - z)^(3/2)]
/// (z the height above the top of the base, H the flow height). Two fits over the bulk, the
/// layers whose centres lie at least `exclusion` above the base and below the free surface:
///
/// - the fixed exponent: A by linear least squares, with its standard error;
/// - the free exponent: v(z) = vs - C (H - z)^n with vs, C and n free (a slip velocity at the
///   base is allowed, so a linear profile gives n = 1 exactly); for each n, vs and C are a
///   linear least-squares problem, n minimises the residual (a scan, a golden-section search,
///   then Gauss-Newton on all three). The standard errors come from the linearised model at the
///   optimum: cov = s^2 (J^T J)^-1 with s^2 = RSS / (N - 3).
///
/// Any consistent units: layerProfile -bagnold fits vx / sqrt(g <d>) against z / <d>.

#include <vector>

namespace dem::post {

struct BagnoldFit {
    double flowHeight = 0;  ///< H
    double exclusion = 0;   ///< left out at each boundary
    double zFrom = 0;       ///< the lowest and highest fitted heights
    double zTo = 0;
    int points = 0;         ///< fitted points

    // Fixed exponent 3/2: v = A [H^1.5 - (H - z)^1.5].
    double amplitude = 0;       ///< A
    double amplitudeError = 0;  ///< its standard error
    double amplitudeRms = 0;    ///< rms residual of this fit

    // Free exponent: v = vs - C (H - z)^n.
    double exponent = 0;        ///< n
    double exponentError = 0;   ///< its standard error (0 for an exact fit; NaN where the data fix no n, e.g. a flow at rest)
    double surfaceVelocity = 0; ///< vs
    double surfaceVelocityError = 0;
    double coefficient = 0;     ///< C (equals A for a Bagnold profile without slip)
    double coefficientError = 0;
    double rms = 0;             ///< rms residual of this fit

    /// The free fit's velocity at the base, vs - C H^n (the slip; 0 for Bagnold without slip).
    double baseVelocity() const;
    /// v at height z of the fixed-exponent and of the free-exponent fit.
    double fixedAt(double z) const;
    double freeAt(double z) const;
};

/// Fits the profile (z[k], v[k]) of a flow of height `flowHeight` over the points with
/// exclusion <= z <= flowHeight - exclusion. std::invalid_argument if the sizes differ,
/// flowHeight <= 0, exclusion < 0, a value is not finite, or fewer than 4 points are in the
/// range (three parameters and one degree of freedom for the errors); the message says how many.
BagnoldFit fitBagnold(std::vector<double> const& z, std::vector<double> const& v, double flowHeight, double exclusion);

}  // namespace dem::post
