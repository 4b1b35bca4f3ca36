#pragma once
/// \file NoCohesion.hpp

namespace dem::contact {

/// A dry contact: no liquid bridge, no reach beyond contact.
struct NoCohesion {
    static constexpr double reach() { return 0.0; }
    /// No per-pair constants (ContactLaw::PairConstants).
    struct Constants {};
    static Constants constants(double, double) { return {}; }
};

}  // namespace dem::contact
