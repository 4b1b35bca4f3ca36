#pragma once
/// \file Random.hpp
/// The toolkit's random numbers: a 64-bit Mersenne twister and our own conversion to [0, 1), so
/// that the same seed gives the same packing with any standard library (the distributions of
/// <random> are implementation-defined).

#include <cstdint>
#include <random>

namespace dem::setup {

class Random {
public:
    explicit Random(std::uint64_t seed) : engine_(seed) {}
    /// Uniform on [0, 1) with 53 random bits.
    double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
    double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }

private:
    std::mt19937_64 engine_;
};

}  // namespace dem::setup
