#include "dem/post/TouchingContacts.hpp"

#include <stdexcept>
#include <string>

namespace dem::post {

bool touching(ParticleArrays const& p, Box const& box, Index i, Index j) {
    Eigen::Vector3d const separation = box.minimumImage(p.position.col(i) - p.position.col(j));
    double const reach = p.radius[i] + p.radius[j];
    return separation.squaredNorm() < reach * reach;
}

std::vector<int> touchingContactsPerGrain(ParticleArrays const& p, ContactArrays const& c, Box const& box) {
    std::vector<int> count(static_cast<std::size_t>(p.size()), 0);
    for (auto const& pair : c.ids) {
        Index const i = p.find(pair[0]), j = p.find(pair[1]);
        if (i < 0 || j < 0) {
            throw std::invalid_argument("a contact names grain " + std::to_string(i < 0 ? pair[0] : pair[1]) +
                                        ", which is not in the particles");
        }
        if (!touching(p, box, i, j)) continue;
        ++count[static_cast<std::size_t>(i)];
        ++count[static_cast<std::size_t>(j)];
    }
    return count;
}

}  // namespace dem::post
