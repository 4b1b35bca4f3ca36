#pragma once
/// \file ContactLawSelection.hpp
/// The registry of contact laws: every part a case can select, by the name it has in the case's
/// dictionaries, and its type. It is the only list: the readers of constant/granularProperties
/// and constant/capillaryProperties take their valid names from it, and withContactLaw composes
/// the law the case names from it, so that the pair loop is instantiated once per law and has no
/// run-time branching on the model (docs/developer/adding-a-law.md).
///   normalModel     linear | hertz          (constant/granularProperties)
///   tangentialModel linear | mindlin        (mindlin with hertz only)
///   rollingModel    none | epsd2            (constant/granularProperties)
///   model           none | richefeu | willett  (constant/capillaryProperties; viscosity 0: no viscous part)

#include "dem/app/CaseSettings.hpp"
#include "dem/contact/Laws.hpp"
#include "dem/contact/cohesion/WillettCapillary.hpp"
#include "dem/contact/rolling/ElasticPlasticRolling.hpp"
#include "dem/contact/rolling/NoRolling.hpp"

#include <string>
#include <string_view>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

namespace dem::app {

/// A registered part: the name a case gives it, and its type.
template <class Part>
struct Registered {
    using type = Part;
    std::string_view name;
};

inline constexpr std::tuple normalModels{Registered<contact::LinearSpringDashpot>{"linear"},
                                         Registered<contact::HertzSpringDashpot>{"hertz"}};
inline constexpr std::tuple tangentialModels{Registered<contact::CoulombSpringDashpot>{"linear"},
                                             Registered<contact::MindlinSpringDashpot>{"mindlin"}};
inline constexpr std::tuple rollingModels{Registered<contact::NoRolling>{"none"}, Registered<contact::ElasticPlasticRolling>{"epsd2"}};
inline constexpr std::tuple capillaryModels{Registered<contact::NoCohesion>{"none"}, Registered<contact::RichefeuCapillary>{"richefeu"},
                                            Registered<contact::WillettCapillary>{"willett"}};

/// The names of a registry's parts, in order (a reader's valid choices).
template <class... Parts>
std::vector<std::string> registeredNames(std::tuple<Registered<Parts>...> const& models) {
    return std::apply([](auto const&... m) { return std::vector<std::string>{std::string(m.name)...}; }, models);
}

/// Whether a normal and a tangential part go together: Mindlin's stiffness is that of a Hertz
/// contact.
template <class Normal, class Tangential>
constexpr bool compatibleParts() {
    return !std::is_same_v<Tangential, contact::MindlinSpringDashpot> || std::is_same_v<Normal, contact::HertzSpringDashpot>;
}

/// Each part built from the case's settings.
inline contact::LinearSpringDashpot makePart(std::type_identity<contact::LinearSpringDashpot>, GranularProperties const& g) {
    return {g.normalStiffness, g.normalDamping};
}
inline contact::HertzSpringDashpot makePart(std::type_identity<contact::HertzSpringDashpot>, GranularProperties const& g) {
    return contact::HertzSpringDashpot::withDampingRatio(g.youngModulus, g.poissonRatio, g.dampingRatio, g.density);
}
inline contact::CoulombSpringDashpot makePart(std::type_identity<contact::CoulombSpringDashpot>, GranularProperties const& g) {
    return {g.tangentialStiffness, g.tangentialDamping, g.friction};
}
inline contact::MindlinSpringDashpot makePart(std::type_identity<contact::MindlinSpringDashpot>, GranularProperties const& g) {
    return contact::MindlinSpringDashpot::of(g.youngModulus, g.poissonRatio, g.dampingRatio, g.friction, g.density);
}

inline contact::NoRolling makePart(std::type_identity<contact::NoRolling>, GranularProperties const&) { return {}; }
inline contact::ElasticPlasticRolling makePart(std::type_identity<contact::ElasticPlasticRolling>, GranularProperties const& g) {
    return {g.rollingFriction};
}

/// Calls f(part) with the registered part named `name` (one of `models`, which the reader checked).
template <class Models, class F>
void withRegistered(Models const& models, std::string_view name, F&& f) {
    std::apply([&](auto const&... m) { (((m.name == name) ? (f(std::type_identity<typename std::decay_t<decltype(m)>::type>{}), 0) : 0), ...); },
               models);
}

/// Each cohesion part built from the case's settings.
inline contact::RichefeuCapillary makeCohesion(std::type_identity<contact::RichefeuCapillary>, CapillaryProperties const& c) {
    return {c.kappa, c.bridgeVolume, c.lambdaFactor, c.ruptureDistance()};
}
inline contact::WillettCapillary makeCohesion(std::type_identity<contact::WillettCapillary>, CapillaryProperties const& c) {
    return {c.kappa, c.bridgeVolume, c.ruptureDistance()};
}

/// Calls f(normal, tangential, rolling) with the grains' parts the case's settings name.
template <class F>
void withElasticParts(GranularProperties const& g, F&& f) {
    withRegistered(normalModels, g.normalModel, [&](auto normalType) {
        using Normal = typename decltype(normalType)::type;
        withRegistered(tangentialModels, g.tangentialModel, [&](auto tangentialType) {
            using Tangential = typename decltype(tangentialType)::type;
            if constexpr (compatibleParts<Normal, Tangential>()) {
                withRegistered(rollingModels, g.rollingModel, [&](auto rollingType) {
                    f(makePart(normalType, g), makePart(tangentialType, g), makePart(rollingType, g));
                });
            }
        });
    });
}

/// Calls f(law) with the dry contact law the case's granularProperties name (packGenerator's
/// compaction, which runs dry whatever the liquid).
template <class F>
void withDryContactLaw(GranularProperties const& g, F&& f) {
    withElasticParts(g, [&]<class Normal, class Tangential, class Rolling>(Normal const& normal, Tangential const& tangential,
                                                                        Rolling const& rolling) {
        f(contact::ContactLaw<Normal, Tangential, contact::NoCohesion, contact::NoViscous, Rolling>{normal, tangential, {}, {}, rolling});
    });
}

/// Calls f(law) with the contact law the case's settings name: its grains' parts, and its
/// liquid bridge with (viscosity > 0) or without its viscous force.
template <class F>
void withContactLaw(GranularProperties const& g, CapillaryProperties const& c, F&& f) {
    withElasticParts(g, [&]<class Normal, class Tangential, class Rolling>(Normal const& normal, Tangential const& tangential,
                                                                        Rolling const& rolling) {
        withRegistered(capillaryModels, c.model, [&](auto cohesionType) {
            using Cohesion = typename decltype(cohesionType)::type;
            if constexpr (std::is_same_v<Cohesion, contact::NoCohesion>) {
                f(contact::ContactLaw<Normal, Tangential, contact::NoCohesion, contact::NoViscous, Rolling>{normal, tangential, {}, {},
                                                                                                          rolling});
            } else if (c.viscosity == 0.0) {
                f(contact::ContactLaw<Normal, Tangential, Cohesion, contact::NoViscous, Rolling>{
                    normal, tangential, makeCohesion(cohesionType, c), {}, rolling});
            } else {
                f(contact::ContactLaw<Normal, Tangential, Cohesion, contact::BridgeViscous, Rolling>{
                    normal, tangential, makeCohesion(cohesionType, c), {c.viscosity, c.roughness}, rolling});
            }
        });
    });
}

/// How far apart two grains of radius `largestRadius` may be while they interact, centre to
/// centre: the law's interactionRange for a held pair touching at 2 R_max (the ghost width, the
/// check of the periods); the law's own rule, whatever parts the case names.
inline double interactionRange(GranularProperties const& g, CapillaryProperties const& c, double largestRadius) {
    double range = 0.0;
    withContactLaw(g, c, [&](auto const& law) { range = law.interactionRange(2.0 * largestRadius, true); });
    return range;
}

}  // namespace dem::app
