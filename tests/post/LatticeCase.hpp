#pragma once
// Hand-made case directories for the end-to-end tests of layerProfile and forcePdf
// (tests/applications/LayerProfileTest.cpp and ForcePdfTest.cpp): a simple-cubic lattice
// (Lattice.hpp) of 20 mobile layers of 1 mm grains on a fixed layer, in a periodic 3 x 3 cell,
// moving down-slope as a plug over a linear shear zone, with the lateral nearest-neighbour pairs
// as contacts carrying prescribed forces. Needs dem::vtkio (the applications' tests link it).

#include "Lattice.hpp"

#include "dem/core/ContactArrays.hpp"
#include "dem/vtkio/ContactFile.hpp"
#include "dem/vtkio/ParticleFile.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace dem::test {

struct LatticeCase {
    static constexpr double d = 1e-3;       // grain diameter and lattice spacing [m]
    static constexpr int n = 3;             // 3 x 3 grains per layer
    static constexpr int layers = 20;       // mobile layers: with nLayers 20, one per analysis layer
    static constexpr int shearLayers = 6;   // the shear zone: plug from layer 6 up
    static constexpr double g = 9.81;       // constant/gravity
    static constexpr double rho = 2600.0;   // constant/granularProperties (Table 1)
    // Contact forces in units of <m> g (bin interiors of the tests' forcePdfDict):
    static constexpr double fluidNormal = 2.4, fluidTangential = 0.7;         // every pair below the boundary
    static constexpr double solidTensile = -1.2, solidCompressive = 3.4;      // x pairs, y pairs above it
    static constexpr double solidTangential = 1.2;
    static constexpr int pairsPerLayer = 2 * n * n;  // one +x and one +y neighbour per grain (periodic)

    /// The plug's speed times the shear profile: v_k = plug min(1, (k + 1/2) / 6).
    static double velocity(int layer, double plug) { return plug * std::min(1.0, (layer + 0.5) / shearLayers); }
    /// <m> g: the mean mass of the (equal) mobile grains times g [N].
    static double forceUnit() { return rho * std::numbers::pi / 6.0 * d * d * d * g; }
};

inline std::string dictionaryHeader(std::string const& location, std::string const& object) {
    return "FoamFile\n{\n    format ascii;\n    class dictionary;\n    location \"" + location + "\";\n    object " +
           object + ";\n}\n";
}

inline void writeCaseText(std::filesystem::path const& file, std::string const& text) {
    std::filesystem::create_directories(file.parent_path());
    std::ofstream(file) << text;
}

/// system/, constant/ of the case (layerProfileDict and forcePdfDict included).
inline void writeLatticeCaseSettings(std::filesystem::path const& root) {
    using C = LatticeCase;
    writeCaseText(root / "system" / "layerProfileDict",
                  dictionaryHeader("system", "layerProfileDict") +
                      // The hand-counted boundaries of the application tests follow the paper's rule as read.
                      "nLayers 20;\nthreshold 0.05;\ncriterion neighbourRatio;\n");
    writeCaseText(root / "system" / "forcePdfDict", dictionaryHeader("system", "forcePdfDict") +
                                                        "bins 4;\nbinning linear;\nnormalRange (-2 4);\n"
                                                        "tangentialRange (0 2);\n");
    writeCaseText(root / "constant" / "gravity", dictionaryHeader("constant", "gravity") + "g 9.81;\ninclination 25;\n");
    writeCaseText(root / "constant" / "granularProperties",
                  dictionaryHeader("constant", "granularProperties") +
                      "rho 2600;\nkn 1e6;\nkt 8e5;\ngammaN 0.5;\ngammaT 0.5;\nmu 0.4;\n");
    writeCaseText(root / "constant" / "domain",
                  dictionaryHeader("constant", "domain") + "period (" + std::to_string(C::n * C::d) + " " +
                      std::to_string(C::n * C::d) + ");\n");
}

/// A time folder: the lattice moving as the plug `plug` m/s over the shear zone, and its
/// lateral pairs with the forces of LatticeCase; `withContacts` false leaves contacts.vtp out.
inline void writeLatticeTimeFolder(std::filesystem::path const& root, std::string const& name, double time,
                                   double plug, bool withContacts = true) {
    using C = LatticeCase;
    auto p = simpleCubic(C::n, C::layers, C::d);
    for (Index i = 0; i < p.size(); ++i) {
        int const layer = static_cast<int>(i / (C::n * C::n)) - 1;  // -1: the base
        if (layer >= 0) p.velocity(0, i) = C::velocity(layer, plug);
    }
    Box const box = periodicCell(C::n, C::d);
    std::filesystem::create_directories(root / name);
    vtkio::FrameInfo info;
    info.time = time;
    vtkio::writeParticles(root / name / "particles.vtp", p, info, vtkio::WriteFormat::ascii);
    if (!withContacts) return;

    ContactArrays c;
    c.resize(static_cast<Index>(C::layers) * C::pairsPerLayer);
    double const unit = C::forceUnit();
    Index k = 0;
    for (int layer = 0; layer < C::layers; ++layer) {
        bool const solid = layer >= C::shearLayers;
        for (int i = 0; i < C::n; ++i) {
            for (int j = 0; j < C::n; ++j) {
                auto const index = [&](int a, int b) {
                    return static_cast<Index>(layer + 1) * C::n * C::n + ((a + C::n) % C::n) * C::n + (b + C::n) % C::n;
                };
                for (int direction = 0; direction < 2; ++direction, ++k) {  // +x, +y neighbour
                    Index const a = index(i, j), b = direction == 0 ? index(i + 1, j) : index(i, j + 1);
                    c.ids[static_cast<std::size_t>(k)] = {p.id[static_cast<std::size_t>(a)], p.id[static_cast<std::size_t>(b)]};
                    double const normal = solid ? (direction == 0 ? C::solidTensile : C::solidCompressive) : C::fluidNormal;
                    double const tangential = solid ? C::solidTangential : C::fluidTangential;
                    c.normalForce[k] = normal * unit;
                    c.tangentialForce.col(k) << 0.0, 0.6 * tangential * unit, 0.8 * tangential * unit;  // |.| = tangential
                    c.tangentialSpring.col(k).setZero();
                    c.bridge[static_cast<std::size_t>(k)] = normal < 0.0 ? 1 : 0;
                }
            }
        }
    }
    vtkio::writeContacts(root / name / "contacts.vtp", c, p, box, info, vtkio::WriteFormat::ascii);
}

/// The analysis tests' case: the settings and two time folders, 0.1 (plug 0.2 m/s) and 0.2
/// (plug 0.6 m/s).
inline void writeLatticeCase(std::filesystem::path const& root) {
    writeLatticeCaseSettings(root);
    writeLatticeTimeFolder(root, "0.1", 0.1, 0.2);
    writeLatticeTimeFolder(root, "0.2", 0.2, 0.6);
}

}  // namespace dem::test
