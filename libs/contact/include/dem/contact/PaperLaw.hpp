#pragma once
/// \file PaperLaw.hpp
/// The paper's contact law built in code, for tests and benchmarks that set up a scene without a
/// case directory: Table 1 (k_n 1e6 N/m, k_t 8e5 N/m, gamma_n = gamma_t = 0.5 N s/m, mu 0.4,
/// eta 0.2 Pa s, theta 0) and the defaults of docs/physics.md "Decisions" for the sample's
/// <d> = 1.0667 mm: kappa = sigma_c <d> (sigma_c 117.52 Pa), V_b = (0.1 <d>)^3 = 1.214e-12 m^3,
/// delta_0 = 1e-3 <d>, c = 0.9. A case directory gets the same law from its dictionaries
/// (libs/app ContactLawSelection.hpp).

#include "dem/contact/Laws.hpp"

namespace dem::contact {

struct PaperParameters {
    static constexpr double normalStiffness = 1e6;      ///< k_n [N/m]
    static constexpr double tangentialStiffness = 8e5;  ///< k_t [N/m]
    static constexpr double normalDamping = 0.5;        ///< gamma_n [N s/m]
    static constexpr double tangentialDamping = 0.5;    ///< gamma_t [N s/m]
    static constexpr double friction = 0.4;             ///< mu
    static constexpr double meanDiameter = 1.0667e-3;   ///< <d> [m], docs/physics.md 1
    static constexpr double kappa = 117.52 * meanDiameter;  ///< [N/m]
    static constexpr double bridgeVolume = 1.214e-12;   ///< [m^3]
    static constexpr double viscosity = 0.2;            ///< eta [Pa s]
    static constexpr double roughness = 1e-3 * meanDiameter;  ///< delta_0 [m]
};

/// DryContact, CapillaryContact or WetContact with the paper's parameters.
template <class Law>
Law paperLaw() {
    using P = PaperParameters;
    Law law{};
    law.normal = {P::normalStiffness, P::normalDamping};
    law.tangential = {P::tangentialStiffness, P::tangentialDamping, P::friction};
    if constexpr (Law::hasCohesion) {
        law.cohesion.kappa = P::kappa;
        law.cohesion.bridgeVolume = P::bridgeVolume;
        law.cohesion.lambdaFactor = 0.9;
        law.cohesion.ruptureDistance = RichefeuCapillary::ruptureDistanceOf(P::bridgeVolume, 0.0);
    }
    if constexpr (Law::hasViscous) law.viscous = {P::viscosity, P::roughness};
    return law;
}

}  // namespace dem::contact
