#pragma once
/// \file ParticleArrays.hpp
/// The one owner of particle data: a structure of arrays on Eigen (docs/developer/architecture.md, style 8).
/// Vector fields are 3 x N matrices, one column per grain, so that p.position.col(i) is grain i.

#include <Eigen/Core>

#include <cstdint>
#include <limits>
#include <unordered_map>
#include <vector>

namespace dem {

using Index = std::int64_t;
using GrainId = std::int64_t;

struct ParticleArrays {
    Eigen::Matrix3Xd position;         ///< centre [m]
    Eigen::Matrix3Xd velocity;         ///< [m/s]
    Eigen::Matrix3Xd angularVelocity;  ///< [rad/s]
    Eigen::Matrix3Xd force;            ///< accumulated force [N]
    Eigen::Matrix3Xd torque;           ///< accumulated torque [N m]
    Eigen::VectorXd radius;            ///< [m]
    Eigen::VectorXd mass;              ///< [kg] (set from radius and density, see setDensity)
    Eigen::VectorXd invMass;           ///< 1/m, 0 for a fixed grain [1/kg]
    Eigen::VectorXd invInertia;        ///< 1/I with I = (2/5) m R^2, 0 for a fixed grain [1/(kg m^2)]
    std::vector<GrainId> id;           ///< stable grain id (survives reordering)
    std::vector<std::uint8_t> fixed;   ///< 1 for a glued base grain (never integrated), else 0

    Index size() const { return static_cast<Index>(id.size()); }
    bool empty() const { return id.empty(); }

    /// Resize every array to n grains; new entries are zero.
    void resize(Index n);

    /// Mass and inertia of solid spheres of density rho [kg/m^3]; fixed grains get zero inverses.
    void setDensity(double rho);

    /// Zero the force and torque accumulators.
    void clearForces();

    /// Apply a permutation: new grain k is old grain order[k]. Every array moves together.
    void reorder(std::vector<Index> const& order);

    /// Index of a grain id (rebuilt lazily after resize/reorder). Throws if the id is unknown.
    Index indexOf(GrainId gid) const;

    /// Index of a grain id, or -1.
    Index find(GrainId gid) const;

    /// Number of grains with fixed == 0.
    Index mobileCount() const;

private:
    void rebuildIndex() const;
    mutable std::unordered_map<GrainId, Index> index_;
    mutable bool indexValid_ = false;
};

}  // namespace dem
