#pragma once
/// \file VtkioTestSupport.hpp
/// Shared pieces of the dem::vtkio tests: a scratch folder, random grains and pairs, exact
/// comparisons and whole-file text.

#include "dem/core/ContactArrays.hpp"
#include "dem/core/ParticleArrays.hpp"
#include "dem/vtkio/WriteFormat.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <limits>
#include <random>
#include <set>
#include <sstream>
#include <string>

namespace dem::vtkio {

/// How GoogleTest names a format in test output ("binary", "ascii").
inline void PrintTo(WriteFormat format, std::ostream* out) {
    *out << (format == WriteFormat::binary ? "binary" : "ascii");
}

}  // namespace dem::vtkio

namespace dem::vtkio::test {

/// A fresh folder under the system temporary folder, removed with everything in it at the end.
class ScratchFolder {
public:
    ScratchFolder() {
        auto const* info = ::testing::UnitTest::GetInstance()->current_test_info();
        std::string name = "dem-vtkio-";
        if (info) name += std::string(info->test_suite_name()) + "-" + info->name();
        for (char& ch : name) {
            if (ch == '/') ch = '_';
        }
        path_ = std::filesystem::temp_directory_path() / name;
        std::filesystem::remove_all(path_);
        std::filesystem::create_directories(path_);
    }
    ~ScratchFolder() {
        std::error_code ignored;
        std::filesystem::remove_all(path_, ignored);
    }
    ScratchFolder(ScratchFolder const&) = delete;
    ScratchFolder& operator=(ScratchFolder const&) = delete;
    std::filesystem::path const& path() const { return path_; }
    std::filesystem::path operator/(std::string const& name) const { return path_ / name; }

private:
    std::filesystem::path path_;
};

/// True if a and b have the same bits (so -0.0 differs from 0.0, and the test of "exact" is
/// stricter than ==).
inline bool sameBits(double a, double b) {
    return std::memcmp(&a, &b, sizeof a) == 0;
}

/// A finite double drawn from all 2^64 bit patterns: every exponent, subnormals and signs, the
/// hardest test of a text round trip.
inline double anyFiniteDouble(std::mt19937_64& rng) {
    for (;;) {
        std::uint64_t const bits = rng();
        double x;
        std::memcpy(&x, &bits, sizeof x);
        if (std::isfinite(x)) return x;
    }
}

/// n grains whose positions, velocities and angular velocities are drawn from every finite
/// double's bit pattern and whose radii are their positive counterparts (nonzero), so that an
/// exact round trip is tested on the hardest values; ids 2^40 + 3 i, with the int64 extremes and
/// 0 among them, and random fixed flags.
inline ParticleArrays randomParticles(Index n, std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    ParticleArrays p;
    p.resize(n);
    for (Index i = 0; i < n; ++i) {
        for (int d = 0; d < 3; ++d) {
            p.position(d, i) = anyFiniteDouble(rng);
            p.velocity(d, i) = anyFiniteDouble(rng);
            p.angularVelocity(d, i) = anyFiniteDouble(rng);
        }
        do {
            p.radius[i] = std::abs(anyFiniteDouble(rng));
        } while (p.radius[i] == 0);
        p.id[i] = (std::int64_t{1} << 40) + 3 * i;
        p.fixed[i] = static_cast<std::uint8_t>(rng() % 2);
    }
    if (n > 2) {
        p.id[0] = std::numeric_limits<std::int64_t>::max();
        p.id[1] = std::numeric_limits<std::int64_t>::min();
        p.id[2] = 0;
    }
    return p;
}

/// n distinct pairs between random distinct grains of p (n well below the number of pairs), with
/// arbitrary finite doubles for the forces and springs (every bit pattern) and random bridge flags.
inline ContactArrays randomContacts(ParticleArrays const& p, Index n, std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    ContactArrays c;
    c.resize(n);
    std::set<std::pair<Index, Index>> used;  // a pair appears once, in either order
    for (Index k = 0; k < n; ++k) {
        Index i = 0;
        Index j = 0;
        do {
            i = static_cast<Index>(rng() % p.size());
            j = static_cast<Index>((i + 1 + rng() % (p.size() - 1)) % p.size());
        } while (!used.insert(std::minmax(i, j)).second);
        c.ids[k] = {p.id[i], p.id[j]};
        c.normalForce[k] = anyFiniteDouble(rng);
        for (int d = 0; d < 3; ++d) {
            c.tangentialForce(d, k) = anyFiniteDouble(rng);
            c.tangentialSpring(d, k) = anyFiniteDouble(rng);
        }
        c.bridge[k] = static_cast<std::uint8_t>(rng() % 2);
    }
    return c;
}

/// The bytes of a file.
inline std::string fileText(std::filesystem::path const& file) {
    std::ifstream in(file, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

inline void writeText(std::filesystem::path const& file, std::string const& text) {
    std::ofstream(file, std::ios::binary) << text;
}

}  // namespace dem::vtkio::test
