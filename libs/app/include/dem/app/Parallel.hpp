#pragma once
/// \file Parallel.hpp
/// What wetFlowSolver -parallel asks of the ranks of its run, beyond the time loop's exchanges
/// (solver::Domain): gathering, agreeing on failures, and making each rank's domain. libs/parallel
/// implements it over MPI; the applications' library knows no message library.

#include "dem/app/Decomposition.hpp"
#include "dem/core/Box.hpp"
#include "dem/solver/Domain.hpp"

#include <exception>
#include <memory>
#include <string>
#include <vector>

namespace dem::app {

/// Thrown on the ranks other than the one whose failure is reported (Parallel::agreeOn): they
/// exit non-zero without a message of their own.
struct PeerFailure : std::exception {
    char const* what() const noexcept override { return "another rank failed"; }
};

class Parallel {
public:
    virtual ~Parallel() = default;
    virtual int rank() const = 0;
    virtual int size() const = 0;
    /// Every rank's `bytes`, in rank order, on every rank.
    virtual std::vector<std::string> allGather(std::string const& bytes) = 0;
    /// The lowest rank where `failed`, or -1, on every rank.
    virtual int firstFailing(bool failed) = 0;
    virtual void barrier() = 0;
    /// Ends every rank at once (a failure that the others cannot be told of in step).
    [[noreturn]] virtual void abort(int code) = 0;
    /// This rank's subdomain of `cut`: ghosts within `ghostWidth` of it, exchanged with the
    /// subdomains within `neighbourWidth`.
    virtual std::unique_ptr<solver::Domain> domain(Decomposition const& cut, Box const& box, double ghostWidth,
                                                   double neighbourWidth) = 0;

    /// Runs f on every rank; where it throws on any, the lowest such rank rethrows its exception
    /// and the others throw PeerFailure.
    template <class F>
    void agreeOn(F&& f) {
        std::exception_ptr failure;
        try {
            f();
        } catch (...) {
            failure = std::current_exception();
        }
        int const first = firstFailing(failure != nullptr);
        if (first < 0) return;
        if (first == rank()) std::rethrow_exception(failure);
        throw PeerFailure{};
    }
};

}  // namespace dem::app
