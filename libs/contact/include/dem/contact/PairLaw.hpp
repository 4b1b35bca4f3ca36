#pragma once
/// \file PairLaw.hpp
/// The contract between a contact law and the pair loop (libs/pairloop): what the loop asks of a
/// law, and nothing about the law's parts, names or layout (docs/developer/adding-a-law.md).

#include "dem/contact/PairForce.hpp"
#include "dem/contact/PairGeometry.hpp"
#include "dem/contact/PairState.hpp"

#include <array>
#include <concepts>
#include <type_traits>

namespace dem::contact {

/// A pair law: a value type (copied into each thread, no pointers to follow) with
/// - `constantColumns` and `pairConstants(R_i, R_j)`: its per-pair constants, that many doubles,
///   which the loop keeps per listed pair between list builds;
/// - `interactionRange(state, touching)`: how far apart the centres of a pair in that state may be
///   while it interacts (and the same on lanes and on the scans' masks, with `reach()` the most a
///   held pair reaches beyond touching, the Verlet list's margin);
/// - `actsApart`: whether held pairs apart interact (they get a batch of their own);
/// - `release(state)`: what a pair that stopped interacting keeps;
/// - `hasRolling`: whether its pairs keep a rolling torque besides their PairState (which the
///   list then carries alongside the states: VerletList::rollingTorques);
/// - the force of one pair, `law(geometry, kinematics, state, dt, constants)`, or with rolling
///   resistance `law(geometry, kinematics, state, rollingTorque, dt, constants)`, which the
///   batched evaluation (`evaluate`, `evaluateApart`) gives lanes at a time with the same
///   arithmetic.
template <class L>
concept PairLaw = std::is_trivially_copyable_v<L> &&
                  requires(L const& law, PairState const& held, PairState& state, PairGeometry const& g, PairKinematics const& k,
                           double dt, typename L::PairConstants const& c, Eigen::Vector3d& rolling) {
                      { L::constantColumns } -> std::convertible_to<int>;
                      { L::actsApart } -> std::convertible_to<bool>;
                      { L::hasRolling } -> std::convertible_to<bool>;
                      requires L::hasRolling || requires { { law(g, k, state, dt, c) } -> std::same_as<PairForce>; };
                      requires !L::hasRolling || requires { { law(g, k, state, rolling, dt, c) } -> std::same_as<PairForce>; };
                      requires std::same_as<typename L::PairConstants, std::array<double, L::constantColumns>>;
                      { law.pairConstants(1.0, 1.0) } -> std::same_as<typename L::PairConstants>;
                      { law.interactionRange(held, 1.0) } -> std::same_as<double>;
                      { law.reach() } -> std::same_as<double>;
                      L::release(state);
                  };

}  // namespace dem::contact
