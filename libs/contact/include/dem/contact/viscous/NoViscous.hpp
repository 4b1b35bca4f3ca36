#pragma once
/// \file NoViscous.hpp

namespace dem::contact {

/// No viscous force in the liquid bridge (`viscosity 0;` or a dry scene).
struct NoViscous {};

}  // namespace dem::contact
