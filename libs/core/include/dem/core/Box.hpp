#pragma once
/// \file Box.hpp
/// The simulation domain: periodic in x and y where a period is given (> 0), open otherwise; z is
/// always open (docs/user/case-format.md, constant/domain). Minimum image, no ghost copies (docs/developer/architecture.md).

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

    /// The nearest image of a separation between two positions inside the box (wrapped, so at
    /// most one period apart in each periodic direction): compare and subtract, no division, so
    /// loops over the grains vectorise. The pair loop's r_ij; how far a grain moved since the
    /// neighbour list was built.
    struct Displacement {
        double lx = 0.0, ly = 0.0;  ///< periods, 0 when open
        double hx = 0.0, hy = 0.0;  ///< half periods, infinite when open
        /// dx, dy brought to their nearest image (at most one period off).
        void apply(double& dx, double& dy) const {
            dx -= dx > hx ? lx : (dx < -hx ? -lx : 0.0);
            dy -= dy > hy ? ly : (dy < -hy ? -ly : 0.0);
        }
        /// |x - r|^2 by the nearest image.
        double squared(double const* x, double const* r) const {
            double dx = x[0] - r[0], dy = x[1] - r[1];
            double const dz = x[2] - r[2];
            apply(dx, dy);
            return dx * dx + dy * dy + dz * dz;
        }
    };
    Displacement displacement() const {
        double const inf = HUGE_VAL;
        return {periodicX() ? periodX : 0.0, periodicY() ? periodY : 0.0, periodicX() ? 0.5 * periodX : inf,
                periodicY() ? 0.5 * periodY : inf};
    }

    /// A position brought into [0, period) in each periodic direction.
    Eigen::Vector3d wrap(Eigen::Vector3d r) const {
        if (periodicX()) r.x() -= periodX * std::floor(r.x() / periodX);
        if (periodicY()) r.y() -= periodY * std::floor(r.y() / periodY);
        return r;
    }
};

}  // namespace dem
