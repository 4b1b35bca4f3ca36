#pragma once
/// \file CaseSettings.hpp
/// The case's dictionaries as typed settings (docs/user/case-format.md). Each reader checks its values
/// (file:line, what was expected) and warns about keywords it does not know.

#include "dem/caseio/CaseDirectory.hpp"
#include "dem/caseio/Dictionary.hpp"
#include "dem/core/Box.hpp"
#include "dem/integrate/VelocityVerlet.hpp"

#include <iosfwd>
#include <string>

namespace dem::app {

/// constant/granularProperties: the symbols of the paper's Table 1, the elastic constants of a
/// Hertz-Mindlin contact, and the rolling resistance.
struct GranularProperties {
    double density = 2600.0;          ///< rho [kg/m^3]
    std::string normalModel = "linear";      ///< linear | hertz (ContactLawSelection.hpp)
    std::string tangentialModel = "linear";  ///< linear | mindlin
    double normalStiffness = 1e6;     ///< kn [N/m] (linear)
    double tangentialStiffness = 8e5; ///< kt [N/m] (linear)
    double normalDamping = 0.5;       ///< gammaN [N s/m] (linear)
    double tangentialDamping = 0.5;   ///< gammaT [N s/m] (linear)
    double friction = 0.4;            ///< mu
    double youngModulus = 0.0;        ///< E [Pa] (hertz)
    double poissonRatio = 0.0;        ///< nu (hertz)
    double restitution = 1.0;         ///< e of a head-on collision (hertz)
    double dampingRatio = 0.0;        ///< zeta, solved from e once, where the file is read (hertz)
    std::string rollingModel = "none";  ///< none | epsd2 (ContactLawSelection.hpp)
    double rollingFriction = 0.0;     ///< mu_r (epsd2)
    bool hertz() const { return normalModel == "hertz"; }
    /// The normal stiffness [N/m] and damping [N s/m] of two grains of radius R: kn and gammaN,
    /// or a Hertz contact's at an overlap of 1 % of R (for what needs one number: packGenerator's
    /// walls and compaction stress, the check of the capillary pull's overlap).
    double stiffnessAt(double radius) const;
    double dampingAt(double radius) const;
};

/// constant/capillaryProperties (paper eqs. 3-6; defaults of docs/physics.md "Decisions").
struct CapillaryProperties {
    std::string model = "none";  ///< none, or a registered capillary model (ContactLawSelection.hpp)
    double kappa = 0.0;          ///< [N/m]: sigma_c <d>, or 2 pi gamma_s cos(theta)
    double contactAngle = 0.0;   ///< theta [rad]
    double bridgeVolume = 0.0;   ///< V_b [m^3]
    double viscosity = 0.0;      ///< eta [Pa s]
    double roughness = 0.0;      ///< delta_0 [m]
    double lambdaFactor = 0.9;   ///< c of eq. 5
    double ruptureDistance() const;  ///< d_rupt = (1 + theta/2) V_b^(1/3) [m]
    bool wet() const { return model != "none"; }
};

/// constant/gravity.
struct GravitySettings {
    double magnitude = 9.81;   ///< g [m/s^2]
    double inclination = 0.0;  ///< alpha [degrees]
};

/// system/controlDict.
struct ControlSettings {
    std::string startFrom = "latestTime";  ///< latestTime | startTime
    double startTime = 0.0;
    double endTime = 0.0;
    double deltaT = 0.0;
    std::string writeControl = "runTime";  ///< runTime | timeStep
    double writeInterval = 0.0;
    bool binary = true;                    ///< writeFormat binary | ascii
    bool writeContacts = true;
    int timePrecision = 6;
    // Extensions (documented in docs/user/case-format.md):
    integrate::DampingVelocity dampingVelocity = integrate::DampingVelocity::predicted;
    double skinFactor = 0.1;               ///< Verlet skin as a fraction of d_min
    double energyInterval = 0.0;           ///< s between energy.dat rows (0: writeInterval / 10)
    double progressInterval = 5.0;         ///< wall seconds between progress lines
    double maxOverlap = 0.05;              ///< failure: overlap / smaller radius
    double maxStepTravel = 0.02;           ///< failure: |v| dt / smallest radius
    double maxEnergyGain = 2.0;            ///< failure: energy created beyond gravity's work / (N <m> g <d>/2)
    int threads = 0;                       ///< pair-loop threads, 0: automatic
    bool sortGrains = true;                ///< sort the grains in space at each list rebuild
};

GranularProperties readGranularProperties(caseio::CaseDirectory const& run, std::ostream& log);
/// meanDiameter: the sample's number-mean diameter <d>, for the defaults of kappa, V_b, delta_0.
CapillaryProperties readCapillaryProperties(caseio::CaseDirectory const& run, double meanDiameter, std::ostream& log);
GravitySettings readGravity(caseio::CaseDirectory const& run, std::ostream& log);
ControlSettings readControl(caseio::CaseDirectory const& run, std::ostream& log);
/// constant/domain: `period (Lx Ly);` (0 = open).
Box readDomain(caseio::CaseDirectory const& run, std::ostream& log);
void writeDomain(caseio::CaseDirectory const& run, Box const& box);

/// What an analysis of time folders needs of the case: the domain, g (> 0: it normalises the
/// results) and the grains' density.
struct AnalysisCase {
    Box box;
    double gravity = 0.0;  ///< |g| [m/s^2]
    double density = 0.0;  ///< rho [kg/m^3]
};
/// application and why g must be > 0 complete the message of a case without gravity.
AnalysisCase readAnalysisCase(caseio::CaseDirectory const& run, std::string const& application,
                              std::string const& whyGravity, std::ostream& log);

}  // namespace dem::app
