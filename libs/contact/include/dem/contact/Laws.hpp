#pragma once
/// \file Laws.hpp
/// The contact law's parts, and the paper's laws by name (for tests and benchmarks). A case
/// selects its law from the registry (libs/app ContactLawSelection.hpp), which composes any
/// normal, tangential and cohesion parts that go together.

#include "dem/contact/ContactLaw.hpp"
#include "dem/contact/PairLaw.hpp"
#include "dem/contact/cohesion/RichefeuCapillary.hpp"
#include "dem/contact/normal/HertzSpringDashpot.hpp"
#include "dem/contact/normal/LinearSpringDashpot.hpp"
#include "dem/contact/tangential/CoulombSpringDashpot.hpp"
#include "dem/contact/tangential/MindlinSpringDashpot.hpp"
#include "dem/contact/viscous/BridgeViscous.hpp"

#include <type_traits>

namespace dem::contact {

/// `model none;`: the paper's dry grains.
using DryContact = ContactLaw<LinearSpringDashpot, CoulombSpringDashpot>;
/// `model richefeu; viscosity 0;`: capillary bridges without their viscous force.
using CapillaryContact = ContactLaw<LinearSpringDashpot, CoulombSpringDashpot, RichefeuCapillary>;
/// `model richefeu;`: the paper's wet contact (eqs. 2-6).
using WetContact = ContactLaw<LinearSpringDashpot, CoulombSpringDashpot, RichefeuCapillary, BridgeViscous>;

/// `normalModel hertz; tangentialModel mindlin;`: Hertz-Mindlin grains, dry.
using HertzMindlinContact = ContactLaw<HertzSpringDashpot, MindlinSpringDashpot>;

/// Hertz-Mindlin grains of Young modulus E [Pa], Poisson ratio nu, restitution e, friction mu and
/// density rho [kg/m^3]: both parts with the one damping ratio solved from e.
inline HertzMindlinContact hertzMindlinLaw(double youngModulus, double poissonRatio, double restitution, double friction,
                                           double density) {
    auto const normal = HertzSpringDashpot::of(youngModulus, poissonRatio, restitution, density);
    return {normal, MindlinSpringDashpot::of(youngModulus, poissonRatio, normal.dampingRatio, friction, density), {}, {}};
}

// A dry scene pays nothing for capillarity: its law has no bridge part at all.
static_assert(!DryContact::hasCohesion && !DryContact::hasViscous);
static_assert(CapillaryContact::hasCohesion && !CapillaryContact::hasViscous);
static_assert(WetContact::hasCohesion && WetContact::hasViscous);
static_assert(std::is_trivially_copyable_v<WetContact>);
// Each meets the pair loop's contract.
static_assert(PairLaw<DryContact> && PairLaw<CapillaryContact> && PairLaw<WetContact> && PairLaw<HertzMindlinContact>);

}  // namespace dem::contact
