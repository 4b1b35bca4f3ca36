#include "dem/post/SphereSlab.hpp"

#include <algorithm>
#include <numbers>

namespace dem::post {

namespace {
/// The antiderivative of the disc area pi (R^2 - u^2) at height u from the centre.
double discIntegral(double radius, double u) { return std::numbers::pi * (radius * radius * u - u * u * u / 3.0); }
}  // namespace

double capVolume(double radius, double height) {
    double const h = std::clamp(height, 0.0, 2.0 * radius);
    return std::numbers::pi * h * h * (3.0 * radius - h) / 3.0;
}

double sphereVolumeInSlab(double centreZ, double radius, double lower, double upper) {
    double const u1 = std::clamp(lower - centreZ, -radius, radius);
    double const u2 = std::clamp(upper - centreZ, -radius, radius);
    if (u2 <= u1) return 0.0;
    return std::max(0.0, discIntegral(radius, u2) - discIntegral(radius, u1));  // no rounding below 0
}

double sphereFractionInSlab(double centreZ, double radius, double lower, double upper) {
    double const whole = 4.0 / 3.0 * std::numbers::pi * radius * radius * radius;
    return std::clamp(sphereVolumeInSlab(centreZ, radius, lower, upper) / whole, 0.0, 1.0);
}

}  // namespace dem::post
