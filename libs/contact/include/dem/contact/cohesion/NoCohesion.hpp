#pragma once
/// \file NoCohesion.hpp

#include <array>

namespace dem::contact {

/// A dry contact: no liquid bridge, no reach beyond contact.
struct NoCohesion {
    static constexpr double reach() { return 0.0; }
    /// No per-pair constants (ContactLaw::PairConstants).
    static constexpr int constantColumns = 0;
    using Constants = std::array<double, 0>;
    static Constants constants(double, double) { return {}; }
};

}  // namespace dem::contact
