// app::Parallel and solver::Domain over MPI (MpiParallel.hpp; docs/developer/parallel.md).

#include "dem/parallel/MpiParallel.hpp"

#include "dem/app/SceneIO.hpp"
#include "dem/solver/TimeLoop.hpp"

#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>
#include <stdexcept>
#include <unordered_map>
#include <unordered_set>

namespace dem::parallel {

namespace {

void check(int code, char const* what) {
    if (code != MPI_SUCCESS) throw std::runtime_error(std::string("MPI: ") + what + " failed");
}

/// A grain on its way to another subdomain, as owner or as ghost.
struct GrainRecord {
    double x[3], v[3], w[3], dv[3], dw[3], f[3], t[3];
    double radius, mass, invMass, invInertia;
    std::int64_t id;
    std::int32_t owner;  ///< the rank that owns it from now on
    std::uint8_t fixed;  ///< a base grain (0 or 1)
    std::uint8_t ghost;  ///< sent as a ghost (else the receiver owns it)
};

/// A pair's history by ids, its spring seen from the lower id.
struct PairRecord {
    std::int64_t lo, hi;
    double spring[3];
    double rolling[3];  ///< the rolling torque (zero for laws without rolling resistance)
    std::uint8_t bridge, contact;
};

template <class T>
void append(std::vector<char>& out, T const* data, std::size_t count) {
    auto const at = out.size();
    out.resize(at + count * sizeof(T));
    if (count > 0) std::memcpy(out.data() + at, data, count * sizeof(T));
}

template <class T>
std::vector<T> take(std::vector<char> const& in, std::size_t& at, std::size_t count) {
    if (at + count * sizeof(T) > in.size()) throw std::runtime_error("MPI: a message shorter than its header says");
    std::vector<T> out(count);
    if (count > 0) std::memcpy(out.data(), in.data() + at, count * sizeof(T));
    at += count * sizeof(T);
    return out;
}

void copyColumn(Eigen::Matrix3Xd const& m, Index i, double* to) {
    for (int d = 0; d < 3; ++d) to[d] = m(d, i);
}
void setColumn(Eigen::Matrix3Xd& m, Index i, double const* from) {
    for (int d = 0; d < 3; ++d) m(d, i) = from[d];
}

class MpiDomain final : public solver::Domain {
public:
    MpiDomain(MPI_Comm comm, app::Decomposition const& cut, Box const& box, double ghostWidth, double neighbourWidth)
        : comm_(comm), cut_(cut), box_(box), ghostWidth_(ghostWidth) {
        MPI_Comm_rank(comm_, &rank_);
        MPI_Comm_size(comm_, &size_);
        if (cut_.subdomains != size_) throw std::invalid_argument("MpiDomain: the cut has not one subdomain per rank");
        neighbours_ = cut_.neighboursOf(rank_, box, neighbourWidth);
        for (std::size_t s = 0; s < neighbours_.size(); ++s) slot_[neighbours_[s]] = static_cast<int>(s);
        sendIndex_.resize(neighbours_.size());
        receiveIndex_.resize(neighbours_.size());
    }

    bool exchanges() const override { return size_ > 1; }
    int rank() const override { return rank_; }

    void sum(double* values, int count) override {
        check(MPI_Allreduce(MPI_IN_PLACE, values, count, MPI_DOUBLE, MPI_SUM, comm_), "MPI_Allreduce");
    }
    double maximum(double value) override {
        check(MPI_Allreduce(MPI_IN_PLACE, &value, 1, MPI_DOUBLE, MPI_MAX, comm_), "MPI_Allreduce");
        return value;
    }
    double minimum(double value) override {
        check(MPI_Allreduce(MPI_IN_PLACE, &value, 1, MPI_DOUBLE, MPI_MIN, comm_), "MPI_Allreduce");
        return value;
    }

    SampleMeans sampleMeans(ParticleArrays const& p) override {
        // Every own mobile grain's id, radius and mass on every rank: the serial sum, in id order.
        std::vector<double> mine;
        for (Index i = 0; i < p.size(); ++i) {
            if (p.fixed[static_cast<std::size_t>(i)] != 0) continue;
            mine.insert(mine.end(), {static_cast<double>(p.id[static_cast<std::size_t>(i)]), p.radius[i],
                                     p.mass.size() > i ? p.mass[i] : 0.0});
        }
        std::vector<double> all = gather(mine);
        ParticleArrays q;
        q.resize(static_cast<Index>(all.size() / 3));
        for (Index k = 0; k < q.size(); ++k) {
            q.id[static_cast<std::size_t>(k)] = static_cast<GrainId>(all[static_cast<std::size_t>(3 * k)]);
            q.radius[k] = all[static_cast<std::size_t>(3 * k + 1)];
            q.mass[k] = all[static_cast<std::size_t>(3 * k + 2)];
        }
        return dem::sampleMeans(q);
    }

    bool agree(std::string const& failure, bool flag) override {
        int values[2] = {failure.empty() ? 0 : size_ - rank_, flag ? 1 : 0};
        check(MPI_Allreduce(MPI_IN_PLACE, values, 2, MPI_INT, MPI_MAX, comm_), "MPI_Allreduce");
        if (values[0] > 0) {
            // The lowest failing rank tells its message; the others fail without one.
            throw solver::NumericalFailure(size_ - values[0] == rank_ ? failure : std::string());
        }
        return values[1] != 0;
    }

    bool fromRoot(bool flag) override {
        int value = flag ? 1 : 0;
        check(MPI_Bcast(&value, 1, MPI_INT, 0, comm_), "MPI_Bcast");
        return value != 0;
    }

    void redistribute(ParticleArrays& p, Eigen::Matrix3Xd& velocity, Eigen::Matrix3Xd& angularVelocity,
                      std::vector<neighbour::PairHistory>& history, bool migrate) override {
        bool const dashpots = velocity.cols() == p.size() && angularVelocity.cols() == p.size() && p.size() > 0;
        auto const record = [&](Index i, int owner, bool ghost) {
            GrainRecord r{};
            copyColumn(p.position, i, r.x);
            copyColumn(p.velocity, i, r.v);
            copyColumn(p.angularVelocity, i, r.w);
            if (dashpots) {
                copyColumn(velocity, i, r.dv);
                copyColumn(angularVelocity, i, r.dw);
            }
            copyColumn(p.force, i, r.f);
            copyColumn(p.torque, i, r.t);
            r.radius = p.radius[i];
            r.mass = p.mass[i];
            r.invMass = p.invMass[i];
            r.invInertia = p.invInertia[i];
            r.id = p.id[static_cast<std::size_t>(i)];
            r.owner = owner;
            r.fixed = p.fixed[static_cast<std::size_t>(i)];
            r.ghost = ghost ? 1 : 0;
            return r;
        };
        std::size_t const count = neighbours_.size();
        std::vector<std::vector<GrainRecord>> grainsTo(count);
        std::vector<Index> kept;              // own grains that stay own
        std::vector<GrainRecord> keptGhosts;  // own grains that left but stay in reach, as ghosts
        std::unordered_map<GrainId, std::vector<int>> sentTo;  // own grain -> the slots it goes to
        std::string failure;
        for (Index i = 0; i < p.size(); ++i) {
            if (solver::isGhost(p.fixed[static_cast<std::size_t>(i)])) continue;
            Eigen::Vector3d const x = box_.wrap(p.position.col(i));
            int const home = cut_.of(x);
            int const owner = migrate ? home : rank_;
            std::vector<int> targets = cut_.within(x, box_, ghostWidth_);
            if (home != owner) targets.push_back(home);  // a grain still owned off its region (the files' owner)
            if (owner != rank_) targets.push_back(owner);
            std::sort(targets.begin(), targets.end());
            targets.erase(std::unique(targets.begin(), targets.end()), targets.end());
            auto& slots = sentTo[p.id[static_cast<std::size_t>(i)]];
            if (owner == rank_) kept.push_back(i);
            for (int const t : targets) {
                bool const ghost = t != owner;
                if (t == rank_) {
                    keptGhosts.push_back(record(i, owner, true));
                    continue;
                }
                auto const found = slot_.find(t);
                if (found == slot_.end()) {
                    if (failure.empty()) {
                        std::ostringstream s;
                        s << "grain " << p.id[static_cast<std::size_t>(i)] << " at (" << x.transpose() << ") reaches subdomain "
                          << t << ", beyond the neighbours of subdomain " << rank_
                          << ": it moved too far between two list builds (reduce deltaT, or cut into fewer subdomains)";
                        failure = s.str();
                    }
                    continue;
                }
                grainsTo[static_cast<std::size_t>(found->second)].push_back(record(i, owner, ghost));
                slots.push_back(found->second);
            }
        }
        agree(failure, false);
        // Each pair's history goes wherever one of its grains that this subdomain owned goes.
        std::vector<std::vector<PairRecord>> pairsTo(count);
        std::vector<int> lastSlot(count, -1);
        for (std::size_t h = 0; h < history.size(); ++h) {
            auto const& entry = history[h];
            PairRecord r{entry.key.lo, entry.key.hi, {}, {}, entry.state.bridge, entry.state.contact};
            for (int d = 0; d < 3; ++d) {
                r.spring[d] = entry.state.tangentialSpring[d];
                r.rolling[d] = entry.rollingTorque[d];
            }
            for (GrainId const id : {entry.key.lo, entry.key.hi}) {
                auto const found = sentTo.find(id);
                if (found == sentTo.end()) continue;
                for (int const s : found->second) {
                    if (lastSlot[static_cast<std::size_t>(s)] == static_cast<int>(h)) continue;  // once per slot
                    lastSlot[static_cast<std::size_t>(s)] = static_cast<int>(h);
                    pairsTo[static_cast<std::size_t>(s)].push_back(r);
                }
            }
        }
        // One message each way per neighbour: grains, then pairs.
        std::vector<std::vector<char>> out(count), in(count);
        std::vector<MPI_Request> requests(count);
        for (std::size_t s = 0; s < count; ++s) {
            std::int64_t const header[2] = {static_cast<std::int64_t>(grainsTo[s].size()),
                                            static_cast<std::int64_t>(pairsTo[s].size())};
            append(out[s], header, 2);
            append(out[s], grainsTo[s].data(), grainsTo[s].size());
            append(out[s], pairsTo[s].data(), pairsTo[s].size());
            check(MPI_Isend(out[s].data(), static_cast<int>(out[s].size()), MPI_BYTE, neighbours_[s], tagGrains, comm_,
                            &requests[s]),
                  "MPI_Isend");
        }
        for (std::size_t s = 0; s < count; ++s) in[s] = receive(neighbours_[s], tagGrains);
        check(MPI_Waitall(static_cast<int>(count), requests.data(), MPI_STATUSES_IGNORE), "MPI_Waitall");

        std::vector<GrainRecord> arrived, ghosts = std::move(keptGhosts);
        for (std::size_t s = 0; s < count; ++s) {
            std::size_t at = 0;
            auto const header = take<std::int64_t>(in[s], at, 2);
            auto const grains = take<GrainRecord>(in[s], at, static_cast<std::size_t>(header[0]));
            auto const pairs = take<PairRecord>(in[s], at, static_cast<std::size_t>(header[1]));
            for (auto const& g : grains) (g.ghost != 0 ? ghosts : arrived).push_back(g);
            for (auto const& r : pairs) {
                contact::PairState state;
                state.tangentialSpring = Eigen::Vector3d(r.spring[0], r.spring[1], r.spring[2]);
                state.bridge = r.bridge;
                state.contact = r.contact;
                history.push_back({neighbour::PairKey(r.lo, r.hi), state, Eigen::Vector3d(r.rolling[0], r.rolling[1], r.rolling[2])});
            }
        }

        // The new arrays: own grains that stayed (in their order), those that arrived, the ghosts.
        auto const n = static_cast<Index>(kept.size() + arrived.size() + ghosts.size());
        ParticleArrays q;
        q.resize(n);
        Eigen::Matrix3Xd qv, qw;
        if (dashpots) {
            qv.setZero(3, n);
            qw.setZero(3, n);
        }
        ghostOwner_.clear();
        Index k = 0;
        for (Index const i : kept) {
            app::copyGrain(p, i, q, k);
            if (dashpots) {
                qv.col(k) = velocity.col(i);
                qw.col(k) = angularVelocity.col(i);
            }
            ++k;
        }
        auto const place = [&](GrainRecord const& r, bool ghost) {
            setColumn(q.position, k, r.x);
            setColumn(q.velocity, k, r.v);
            setColumn(q.angularVelocity, k, r.w);
            setColumn(q.force, k, r.f);
            setColumn(q.torque, k, r.t);
            if (dashpots) {
                setColumn(qv, k, r.dv);
                setColumn(qw, k, r.dw);
            }
            q.radius[k] = r.radius;
            q.mass[k] = r.mass;
            q.invMass[k] = r.invMass;
            q.invInertia[k] = r.invInertia;
            q.id[static_cast<std::size_t>(k)] = r.id;
            q.fixed[static_cast<std::size_t>(k)] = ghost ? static_cast<std::uint8_t>(solver::ghostFlag + r.fixed) : r.fixed;
            if (ghost) ghostOwner_[r.id] = r.owner;
            ++k;
        };
        for (auto const& r : arrived) place(r, false);
        for (auto const& r : ghosts) place(r, true);
        p = std::move(q);
        if (dashpots) {
            velocity = std::move(qv);
            angularVelocity = std::move(qw);
        }
    }

    void indexGhosts(ParticleArrays const& p) override {
        std::size_t const count = neighbours_.size();
        std::vector<std::vector<std::int64_t>> wanted(count);
        for (auto& r : receiveIndex_) r.clear();
        std::unordered_map<GrainId, Index> own;
        std::string failure;
        for (Index i = 0; i < p.size(); ++i) {
            GrainId const id = p.id[static_cast<std::size_t>(i)];
            if (!solver::isGhost(p.fixed[static_cast<std::size_t>(i)])) {
                own.emplace(id, i);
                continue;
            }
            auto const owner = ghostOwner_.find(id);
            auto const s = owner == ghostOwner_.end() ? slot_.end() : slot_.find(owner->second);
            if (s == slot_.end()) {
                failure = "ghost grain " + std::to_string(id) + " has no neighbouring owner";
                continue;
            }
            wanted[static_cast<std::size_t>(s->second)].push_back(id);
            receiveIndex_[static_cast<std::size_t>(s->second)].push_back(i);
        }
        std::vector<MPI_Request> requests(count);
        for (std::size_t s = 0; s < count; ++s) {
            check(MPI_Isend(wanted[s].data(), static_cast<int>(wanted[s].size()), MPI_INT64_T, neighbours_[s], tagWanted,
                            comm_, &requests[s]),
                  "MPI_Isend");
        }
        for (std::size_t s = 0; s < count; ++s) {
            std::vector<char> const bytes = receive(neighbours_[s], tagWanted);
            std::size_t at = 0;
            auto const ids = take<std::int64_t>(bytes, at, bytes.size() / sizeof(std::int64_t));
            sendIndex_[s].clear();
            for (auto const id : ids) {
                auto const found = own.find(id);
                if (found == own.end()) {
                    failure = "subdomain " + std::to_string(neighbours_[s]) + " wants grain " + std::to_string(id) +
                              " of subdomain " + std::to_string(rank_) + ", which does not own it";
                    continue;
                }
                sendIndex_[s].push_back(found->second);
            }
        }
        check(MPI_Waitall(static_cast<int>(count), requests.data(), MPI_STATUSES_IGNORE), "MPI_Waitall");
        if (!failure.empty()) failure = "internal error of the ghost exchange: " + failure;
        agree(failure, false);
    }

    void addFixedGhostForces(ParticleArrays const& p, Eigen::Matrix3Xd& force, Eigen::Matrix3Xd& torque) override {
        // Back along the ghost exchange: each ghost's force and torque, in the order its owner
        // sends it (indexGhosts); the owner adds those of its fixed grains.
        std::size_t const count = neighbours_.size();
        std::vector<std::vector<double>> out(count), in(count);
        std::vector<MPI_Request> requests(2 * count);
        for (std::size_t s = 0; s < count; ++s) {
            in[s].resize(6 * sendIndex_[s].size());
            check(MPI_Irecv(in[s].data(), static_cast<int>(in[s].size()), MPI_DOUBLE, neighbours_[s], tagForces, comm_,
                            &requests[count + s]),
                  "MPI_Irecv");
            for (Index const i : receiveIndex_[s]) {
                for (int d = 0; d < 3; ++d) out[s].push_back(force(d, i));
                for (int d = 0; d < 3; ++d) out[s].push_back(torque(d, i));
            }
            check(MPI_Isend(out[s].data(), static_cast<int>(out[s].size()), MPI_DOUBLE, neighbours_[s], tagForces, comm_,
                            &requests[s]),
                  "MPI_Isend");
        }
        check(MPI_Waitall(static_cast<int>(2 * count), requests.data(), MPI_STATUSES_IGNORE), "MPI_Waitall");
        for (std::size_t s = 0; s < count; ++s) {
            double const* v = in[s].data();
            for (Index const i : sendIndex_[s]) {
                if (p.fixed[static_cast<std::size_t>(i)] != 0) {
                    for (int d = 0; d < 3; ++d) force(d, i) += v[d];
                    for (int d = 0; d < 3; ++d) torque(d, i) += v[3 + d];
                }
                v += 6;
            }
        }
    }

    void updateGhosts(Eigen::Matrix3Xd& position, Eigen::Matrix3Xd& velocity, Eigen::Matrix3Xd& angularVelocity) override {
        std::size_t const count = neighbours_.size();
        sendBuffer_.resize(count);
        receiveBuffer_.resize(count);
        std::vector<MPI_Request> requests(2 * count);
        for (std::size_t s = 0; s < count; ++s) {
            auto& in = receiveBuffer_[s];
            in.resize(9 * receiveIndex_[s].size());
            check(MPI_Irecv(in.data(), static_cast<int>(in.size()), MPI_DOUBLE, neighbours_[s], tagUpdate, comm_,
                            &requests[count + s]),
                  "MPI_Irecv");
        }
        for (std::size_t s = 0; s < count; ++s) {
            auto& out = sendBuffer_[s];
            out.resize(9 * sendIndex_[s].size());
            double* o = out.data();
            for (Index const i : sendIndex_[s]) {
                for (int d = 0; d < 3; ++d) *o++ = position(d, i);
                for (int d = 0; d < 3; ++d) *o++ = velocity(d, i);
                for (int d = 0; d < 3; ++d) *o++ = angularVelocity(d, i);
            }
            check(MPI_Isend(out.data(), static_cast<int>(out.size()), MPI_DOUBLE, neighbours_[s], tagUpdate, comm_, &requests[s]),
                  "MPI_Isend");
        }
        check(MPI_Waitall(static_cast<int>(2 * count), requests.data(), MPI_STATUSES_IGNORE), "MPI_Waitall");
        for (std::size_t s = 0; s < count; ++s) {
            double const* in = receiveBuffer_[s].data();
            for (Index const i : receiveIndex_[s]) {
                for (int d = 0; d < 3; ++d) position(d, i) = *in++;
                for (int d = 0; d < 3; ++d) velocity(d, i) = *in++;
                for (int d = 0; d < 3; ++d) angularVelocity(d, i) = *in++;
            }
        }
    }

private:
    static constexpr int tagGrains = 11, tagWanted = 12, tagUpdate = 13, tagForces = 14;

    std::vector<char> receive(int source, int tag) {
        MPI_Status status;
        check(MPI_Probe(source, tag, comm_, &status), "MPI_Probe");
        int bytes = 0;
        check(MPI_Get_count(&status, MPI_BYTE, &bytes), "MPI_Get_count");
        std::vector<char> in(static_cast<std::size_t>(bytes));
        check(MPI_Recv(in.data(), bytes, MPI_BYTE, source, tag, comm_, MPI_STATUS_IGNORE), "MPI_Recv");
        return in;
    }

    std::vector<double> gather(std::vector<double> const& mine) {
        int const count = static_cast<int>(mine.size());
        std::vector<int> counts(static_cast<std::size_t>(size_)), offsets(static_cast<std::size_t>(size_));
        check(MPI_Allgather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, comm_), "MPI_Allgather");
        int total = 0;
        for (int k = 0; k < size_; ++k) {
            offsets[static_cast<std::size_t>(k)] = total;
            total += counts[static_cast<std::size_t>(k)];
        }
        std::vector<double> all(static_cast<std::size_t>(total));
        check(MPI_Allgatherv(mine.data(), count, MPI_DOUBLE, all.data(), counts.data(), offsets.data(), MPI_DOUBLE, comm_),
              "MPI_Allgatherv");
        return all;
    }

    MPI_Comm comm_;
    app::Decomposition cut_;
    Box box_;
    double ghostWidth_;
    int rank_ = 0, size_ = 1;
    std::vector<int> neighbours_;                 ///< the ranks exchanged with, ascending
    std::unordered_map<int, int> slot_;           ///< rank -> its place in neighbours_
    std::unordered_map<GrainId, int> ghostOwner_; ///< each ghost's owner
    std::vector<std::vector<Index>> sendIndex_, receiveIndex_;
    std::vector<std::vector<double>> sendBuffer_, receiveBuffer_;
};

class MpiWorld final : public app::Parallel {
public:
    MpiWorld() {
        MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
        MPI_Comm_size(MPI_COMM_WORLD, &size_);
    }
    int rank() const override { return rank_; }
    int size() const override { return size_; }

    std::vector<std::string> allGather(std::string const& bytes) override {
        int const count = static_cast<int>(bytes.size());
        std::vector<int> counts(static_cast<std::size_t>(size_)), offsets(static_cast<std::size_t>(size_));
        check(MPI_Allgather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, MPI_COMM_WORLD), "MPI_Allgather");
        long long total = 0;
        for (int k = 0; k < size_; ++k) {
            offsets[static_cast<std::size_t>(k)] = static_cast<int>(total);
            total += counts[static_cast<std::size_t>(k)];
        }
        if (total > (1LL << 31) - 1) throw std::runtime_error("MPI: more than 2 GB to gather");
        std::string all(static_cast<std::size_t>(total), '\0');
        check(MPI_Allgatherv(bytes.data(), count, MPI_CHAR, all.data(), counts.data(), offsets.data(), MPI_CHAR,
                             MPI_COMM_WORLD),
              "MPI_Allgatherv");
        std::vector<std::string> out;
        for (int k = 0; k < size_; ++k) {
            out.push_back(all.substr(static_cast<std::size_t>(offsets[static_cast<std::size_t>(k)]),
                                     static_cast<std::size_t>(counts[static_cast<std::size_t>(k)])));
        }
        return out;
    }

    int firstFailing(bool failed) override {
        int value = failed ? rank_ : size_;
        check(MPI_Allreduce(MPI_IN_PLACE, &value, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD), "MPI_Allreduce");
        return value < size_ ? value : -1;
    }

    void barrier() override { check(MPI_Barrier(MPI_COMM_WORLD), "MPI_Barrier"); }

    [[noreturn]] void abort(int code) override {
        MPI_Abort(MPI_COMM_WORLD, code);
        std::exit(code);
    }

    std::unique_ptr<solver::Domain> domain(app::Decomposition const& cut, Box const& box, double ghostWidth,
                                           double neighbourWidth) override {
        return std::make_unique<MpiDomain>(MPI_COMM_WORLD, cut, box, ghostWidth, neighbourWidth);
    }

private:
    int rank_ = 0, size_ = 1;
};

}  // namespace

MpiSession::MpiSession(int& argc, char**& argv) {
    int provided = 0;
    check(MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided), "MPI_Init_thread");
    world_ = std::make_unique<MpiWorld>();
}

MpiSession::~MpiSession() {
    world_.reset();
    MPI_Finalize();
}

app::Parallel& MpiSession::parallel() { return *world_; }

}  // namespace dem::parallel
