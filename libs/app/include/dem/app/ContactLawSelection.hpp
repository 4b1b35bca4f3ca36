#pragma once
/// \file ContactLawSelection.hpp
/// The one switch point from the case's dictionaries to a compiled contact law (Laws.hpp): the
/// callable is instantiated once per law, so the pair loop has no run-time branching on the model.
///   model none;                     -> DryContact        (no capillary code at all)
///   model richefeu; viscosity 0;    -> CapillaryContact  (no viscous code)
///   model richefeu; viscosity > 0;  -> WetContact

#include "dem/app/CaseSettings.hpp"
#include "dem/contact/Laws.hpp"

#include <utility>

namespace dem::app {

inline contact::LinearSpringDashpot normalPart(GranularProperties const& g) {
    return {g.normalStiffness, g.normalDamping};
}

inline contact::CoulombSpringDashpot tangentialPart(GranularProperties const& g) {
    return {g.tangentialStiffness, g.tangentialDamping, g.friction};
}

inline contact::RichefeuCapillary cohesionPart(CapillaryProperties const& c) {
    return {c.kappa, c.bridgeVolume, c.lambdaFactor, c.ruptureDistance()};
}

template <class F>
decltype(auto) withContactLaw(GranularProperties const& g, CapillaryProperties const& c, F&& f) {
    if (!c.wet()) {
        contact::DryContact law{normalPart(g), tangentialPart(g), {}, {}};
        return std::forward<F>(f)(law);
    }
    if (c.viscosity == 0.0) {
        contact::CapillaryContact law{normalPart(g), tangentialPart(g), cohesionPart(c), {}};
        return std::forward<F>(f)(law);
    }
    contact::WetContact law{normalPart(g), tangentialPart(g), cohesionPart(c), {c.viscosity, c.roughness}};
    return std::forward<F>(f)(law);
}

}  // namespace dem::app
