#pragma once
/// \file Box.hpp
/// The simulation domain: periodic in x and y where a period is given (> 0), open otherwise; z is
/// always open (case-format.md, constant/domain). Minimum image, no ghost copies (architecture.md).

#include <Eigen/Core>

#include <cmath>

namespace dem {

struct Box {
    double periodX = 0.0;  ///< period length in x [m], 0 = open
    double periodY = 0.0;  ///< period length in y [m], 0 = open

    bool periodicX() const { return periodX > 0.0; }
    bool periodicY() const { return periodY > 0.0; }

    /// The nearest image of a separation vector d = r_i - r_j.
    Eigen::Vector3d minimumImage(Eigen::Vector3d d) const {
        if (periodicX()) d.x() -= periodX * std::nearbyint(d.x() / periodX);
        if (periodicY()) d.y() -= periodY * std::nearbyint(d.y() / periodY);
        return d;
    }

    /// A position brought into [0, period) in each periodic direction.
    Eigen::Vector3d wrap(Eigen::Vector3d r) const {
        if (periodicX()) r.x() -= periodX * std::floor(r.x() / periodX);
        if (periodicY()) r.y() -= periodY * std::floor(r.y() / periodY);
        return r;
    }
};

}  // namespace dem
