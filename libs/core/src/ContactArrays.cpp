#include "dem/core/ContactArrays.hpp"

namespace dem {

void ContactArrays::resize(Index n) {
    auto const cols = static_cast<Eigen::Index>(n);
    auto const old = normalForce.size();
    ids.resize(static_cast<std::size_t>(n), {0, 0});
    normalForce.conservativeResize(cols);
    tangentialForce.conservativeResize(3, cols);
    tangentialSpring.conservativeResize(3, cols);
    rollingTorque.conservativeResize(3, cols);
    bridge.resize(static_cast<std::size_t>(n), 0);
    if (cols > old) {
        normalForce.tail(cols - old).setZero();
        tangentialForce.rightCols(cols - old).setZero();
        tangentialSpring.rightCols(cols - old).setZero();
        rollingTorque.rightCols(cols - old).setZero();
    }
}

}  // namespace dem
