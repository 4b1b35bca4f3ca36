#pragma once
/// \file TouchingContacts.hpp
/// The coordination number's contacts: of the pairs in contacts.vtp (in contact, or joined by a
/// liquid bridge across a gap), those whose grains touch, |r_i - r_j| < R_i + R_j with the
/// nearest periodic image (so a pair across a periodic boundary counts, once).

#include "dem/core/Box.hpp"
#include "dem/core/ContactArrays.hpp"
#include "dem/core/ParticleArrays.hpp"

#include <vector>

namespace dem::post {

/// True if grains i and j (indices of p) overlap: |minimumImage(r_i - r_j)| < R_i + R_j.
bool touching(ParticleArrays const& p, Box const& box, Index i, Index j);

/// For every grain of p (by index), the number of pairs of c that touch it. A pair naming a
/// grain id that p does not have is a std::invalid_argument naming the id.
std::vector<int> touchingContactsPerGrain(ParticleArrays const& p, ContactArrays const& c, Box const& box);

}  // namespace dem::post
