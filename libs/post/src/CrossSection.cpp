#include "dem/post/CrossSection.hpp"

#include <stdexcept>

namespace dem::post {

namespace {
/// max(x + R) - min(x - R) along axis `axis` over all grains.
double extent(ParticleArrays const& p, int axis) {
    if (p.empty()) throw std::invalid_argument("no grain to measure the extent of an open direction");
    auto const row = p.position.row(axis).transpose();
    return (row + p.radius).maxCoeff() - (row - p.radius).minCoeff();
}
}  // namespace

CrossSection crossSection(ParticleArrays const& p, Box const& box) {
    CrossSection s;
    s.openX = !box.periodicX();
    s.openY = !box.periodicY();
    s.lengthX = s.openX ? extent(p, 0) : box.periodX;
    s.lengthY = s.openY ? extent(p, 1) : box.periodY;
    return s;
}

}  // namespace dem::post
