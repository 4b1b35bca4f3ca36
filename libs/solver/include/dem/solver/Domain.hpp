#pragma once
/// \file Domain.hpp
/// One subdomain of a parallel run (docs/user/parallel.md, docs/developer/parallel.md): what the
/// time loop asks of the other subdomains. The loop knows no message library; libs/parallel
/// implements this over MPI.
///
/// A subdomain's arrays hold its own grains and, after them or among them, ghost copies of the
/// neighbours' grains within the interaction range plus the Verlet skin. A ghost is flagged in
/// ParticleArrays::fixed with ghostFlag (+ 1 where the grain is a fixed base grain), so that
/// everything that skips fixed grains skips ghosts: they are not integrated (their owner moves
/// them and sends their state each step), not paired with each other nor with fixed grains, not
/// counted in sums. Each pair with a mobile grain is listed by the subdomain of each of its mobile
/// grains; its history has one owner (ownsPair), whose state every rebuild hands on.

#include "dem/core/ParticleArrays.hpp"
#include "dem/core/SampleMeans.hpp"
#include "dem/neighbour/VerletList.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <string>
#include <vector>

namespace dem::solver {

/// ParticleArrays::fixed of a ghost of a mobile grain; ghostFlag + 1 for a ghost of a fixed one.
inline constexpr std::uint8_t ghostFlag = 2;

inline bool isGhost(std::uint8_t flag) { return flag >= ghostFlag; }

/// Whether this subdomain owns the history (and the count, and the output) of the listed pair of
/// grains with flags fI, fJ and ids idI, idJ: a pair of its own grains; a pair of its own mobile
/// grain with a fixed ghost (no other subdomain lists it); of a mobile ghost, where its own grain
/// has the smaller id.
inline bool ownsPair(std::uint8_t fI, GrainId idI, std::uint8_t fJ, GrainId idJ) {
    bool const ghostI = isGhost(fI), ghostJ = isGhost(fJ);
    if (!ghostI && !ghostJ) return true;
    if (ghostI && ghostJ) return false;
    std::uint8_t const ghost = ghostI ? fI : fJ;
    if (ghost != ghostFlag) return true;  // the ghost is a fixed grain
    return ghostI ? idJ < idI : idI < idJ;
}

/// ownsPair for the pair of grains i and j of `p`.
inline bool ownsPair(ParticleArrays const& p, Index i, Index j) {
    return ownsPair(p.fixed[static_cast<std::size_t>(i)], p.id[static_cast<std::size_t>(i)], p.fixed[static_cast<std::size_t>(j)],
                    p.id[static_cast<std::size_t>(j)]);
}

class Domain {
public:
    virtual ~Domain() = default;

    /// False where the run has one subdomain: nothing to exchange, the serial path exactly.
    virtual bool exchanges() const = 0;
    virtual int rank() const = 0;

    /// Sums, maxima and minima over every subdomain (the same result on each).
    virtual void sum(double* values, int count) = 0;
    virtual double maximum(double value) = 0;
    virtual double minimum(double value) = 0;
    /// The sample means of every subdomain's own mobile grains, the same bits as a serial run's.
    virtual SampleMeans sampleMeans(ParticleArrays const& p) = 0;

    /// Every subdomain's `failure` (empty: none) and `flag`, for all at once: throws
    /// NumericalFailure where any failed (with its message on the lowest failing rank, with an
    /// empty one elsewhere), else returns whether any flag was set.
    virtual bool agree(std::string const& failure, bool flag) = 0;
    /// Rank 0's value of `flag`, on every rank.
    virtual bool fromRoot(bool flag) = 0;

    /// The grains handed out where they belong now: with `migrate`, own grains that left the
    /// subdomain go to the new owner; ghosts are dropped and made anew. `velocity` and
    /// `angularVelocity` are the dashpots' velocities (moved with the grains, may be empty);
    /// `history` holds, on entry, the states of the pairs this subdomain owns, and on return those
    /// of the pairs its new grains may form, from their owners.
    virtual void redistribute(ParticleArrays& p, Eigen::Matrix3Xd& velocity, Eigen::Matrix3Xd& angularVelocity,
                              std::vector<neighbour::PairHistory>& history, bool migrate) = 0;
    /// After each redistribute and whatever reordering followed: who sends which ghost.
    virtual void indexGhosts(ParticleArrays const& p) = 0;
    /// At a write: the forces and torques that this subdomain's pairs put on ghosts of fixed
    /// grains, added to those of their owners (whose lists lack the pairs of their fixed grains
    /// with mobile ghosts), so that a fixed grain's `force` is the serial run's.
    virtual void addFixedGhostForces(ParticleArrays const& p, Eigen::Matrix3Xd& force, Eigen::Matrix3Xd& torque) = 0;
    /// Each step: the ghosts' positions and dashpot velocities from their owners.
    virtual void updateGhosts(Eigen::Matrix3Xd& position, Eigen::Matrix3Xd& velocity, Eigen::Matrix3Xd& angularVelocity) = 0;
};

}  // namespace dem::solver
