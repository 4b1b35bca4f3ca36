#include "dem/core/ParticleArrays.hpp"

#include <numbers>
#include <stdexcept>
#include <string>

namespace dem {

namespace {
template <class Matrix>
void permuteColumns(Matrix& m, std::vector<Index> const& order) {
    Matrix out(m.rows(), static_cast<Eigen::Index>(order.size()));
    for (std::size_t k = 0; k < order.size(); ++k) out.col(static_cast<Eigen::Index>(k)) = m.col(order[k]);
    m.swap(out);
}
template <class T>
void permuteVector(std::vector<T>& v, std::vector<Index> const& order) {
    std::vector<T> out(order.size());
    for (std::size_t k = 0; k < order.size(); ++k) out[k] = v[static_cast<std::size_t>(order[k])];
    v.swap(out);
}
}  // namespace

void ParticleArrays::resize(Index n) {
    auto const cols = static_cast<Eigen::Index>(n);
    for (auto* m : {&position, &velocity, &angularVelocity, &force, &torque}) {
        m->conservativeResize(3, cols);
    }
    for (auto* v : {&radius, &mass, &invMass, &invInertia}) v->conservativeResize(cols);
    auto const old = static_cast<Eigen::Index>(id.size());
    if (cols > old) {
        for (auto* m : {&position, &velocity, &angularVelocity, &force, &torque}) {
            m->rightCols(cols - old).setZero();
        }
        for (auto* v : {&radius, &mass, &invMass, &invInertia}) v->tail(cols - old).setZero();
    }
    id.resize(static_cast<std::size_t>(n), 0);
    fixed.resize(static_cast<std::size_t>(n), 0);
    indexValid_ = false;
}

void ParticleArrays::setDensity(double rho) {
    for (Index i = 0; i < size(); ++i) {
        double const r = radius[i];
        double const m = rho * 4.0 / 3.0 * std::numbers::pi * r * r * r;
        mass[i] = m;
        bool const isFixed = fixed[static_cast<std::size_t>(i)] != 0;
        invMass[i] = isFixed ? 0.0 : 1.0 / m;
        invInertia[i] = isFixed ? 0.0 : 1.0 / (0.4 * m * r * r);
    }
}

void ParticleArrays::clearForces() {
    force.setZero();
    torque.setZero();
}

void ParticleArrays::reorder(std::vector<Index> const& order) {
    if (static_cast<Index>(order.size()) != size()) {
        throw std::invalid_argument("ParticleArrays::reorder: permutation of wrong length");
    }
    for (auto* m : {&position, &velocity, &angularVelocity, &force, &torque}) permuteColumns(*m, order);
    for (auto* v : {&radius, &mass, &invMass, &invInertia}) {
        Eigen::VectorXd out(v->size());
        for (std::size_t k = 0; k < order.size(); ++k) out[static_cast<Eigen::Index>(k)] = (*v)[order[k]];
        v->swap(out);
    }
    permuteVector(id, order);
    permuteVector(fixed, order);
    indexValid_ = false;
}

void ParticleArrays::rebuildIndex() const {
    index_.clear();
    index_.reserve(id.size());
    for (std::size_t i = 0; i < id.size(); ++i) index_.emplace(id[i], static_cast<Index>(i));
    indexValid_ = true;
}

Index ParticleArrays::find(GrainId gid) const {
    if (!indexValid_) rebuildIndex();
    auto const it = index_.find(gid);
    return it == index_.end() ? -1 : it->second;
}

Index ParticleArrays::indexOf(GrainId gid) const {
    Index const i = find(gid);
    if (i < 0) throw std::out_of_range("no grain with id " + std::to_string(gid));
    return i;
}

Index ParticleArrays::mobileCount() const {
    Index n = 0;
    for (auto f : fixed) n += (f == 0);
    return n;
}

}  // namespace dem
