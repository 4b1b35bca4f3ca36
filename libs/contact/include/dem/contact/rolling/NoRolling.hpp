#pragma once
/// \file NoRolling.hpp

namespace dem::contact {

/// No rolling resistance (`rollingModel none;`, the paper's grains): a pair exerts no torque
/// beyond its tangential force's, and keeps no rolling history.
struct NoRolling {};

}  // namespace dem::contact
