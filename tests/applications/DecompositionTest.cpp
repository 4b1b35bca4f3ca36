// decomposeCase and reconstructCase on a wet periodic chute, run as a user runs them (issue 28):
// every grain and every pair in exactly one subdomain (a pair with the subdomain of its smaller
// id), the region of each grain the one its position falls in, the reconstruction the original
// time folder value for value, and a run from it the original run bit for bit.

#include "ApplicationTestSupport.hpp"

#include "dem/app/Decomposition.hpp"
#include "dem/caseio/CaseDirectory.hpp"
#include "dem/caseio/Dictionary.hpp"
#include "dem/core/Box.hpp"
#include "dem/vtkio/ContactFile.hpp"
#include "dem/vtkio/ParticleFile.hpp"

#include <cmath>
#include <map>
#include <regex>
#include <set>

namespace {

namespace fs = std::filesystem;
using dem::test::readText;
using dem::test::runApplication;
using dem::test::TemporaryCase;
using dem::test::writeText;

fs::path const chute = fs::path(DEM_SOURCE_DIR) / "tests" / "robustness" / "data" / "wetChute";
double const period = 0.00486;  // constant/domain of the wet chute, in x and in y

void copyChute(fs::path const& to) {
    for (char const* part : {"system", "constant", "0"}) fs::copy(chute / part, to / part, fs::copy_options::recursive);
}

void writeDecomposition(fs::path const& root, std::string const& text) { writeText(root / "system" / "decomposeParDict", text); }

std::string run(std::string const& application, fs::path const& root, std::string const& options = "", int expected = 0) {
    auto const r = runApplication(application, "-case " + root.string() + " " + options);
    EXPECT_EQ(r.status, expected) << application << " " << options << ":\n" << r.output;
    return r.output;
}

/// controlDict's endTime set to `endTime` s, a time folder every 1e-3 s.
void setEnd(fs::path const& root, std::string const& endTime) {
    std::string control = readText(root / "system" / "controlDict");
    control = std::regex_replace(control, std::regex("\nendTime[^;]*;"), "\nendTime " + endTime + ";");
    control = std::regex_replace(control, std::regex("\nwriteControl[^;]*;"), "\nwriteControl runTime;");
    control = std::regex_replace(control, std::regex("\nwriteInterval[^;]*;"), "\nwriteInterval 1e-3;");
    writeText(root / "system" / "controlDict", control);
}

std::string latest(fs::path const& root) { return dem::caseio::CaseDirectory(root).latestTime()->name; }

/// The chute settled for 3 ms (25,000 steps): three time folders with forces, 13 contacts and 24
/// bridges.
class Decomposition : public ::testing::Test {
protected:
    void SetUp() override {
        copyChute(c_.path());
        setEnd(c_.path(), "0.003");
        run("wetFlowSolver", c_.path(), "-quiet");
        last = latest(c_.path());
        writeDecomposition(c_.path(), "numberOfSubdomains 4;\nmethod simple;\nsimpleCoeffs\n{\n    n (2 2 1);\n}\n");
    }
    TemporaryCase c_{"decomposition"};
    std::string last;
};

std::map<dem::GrainId, dem::Index> rowsById(dem::ParticleArrays const& p) {
    std::map<dem::GrainId, dem::Index> rows;
    for (dem::Index i = 0; i < p.size(); ++i) rows[p.id[static_cast<std::size_t>(i)]] = i;
    return rows;
}

TEST_F(Decomposition, EachGrainAndPairIsInOneSubdomainAndTheReconstructionIsTheOriginal) {
    run("decomposeCase", c_.path(), "-latestTime");
    auto const original = dem::vtkio::readParticles(c_.path() / last / "particles.vtp");
    auto const pairs = dem::vtkio::readContactsFrame(c_.path() / last / "contacts.vtp").contacts;
    ASSERT_GT(pairs.size(), 0) << "the chute has no pairs to share out";
    auto const where = rowsById(original.particles);
    dem::Box const box{period, period};
    std::map<dem::GrainId, int> subdomainOf;
    std::set<std::pair<dem::GrainId, dem::GrainId>> seenPairs;
    std::map<dem::GrainId, std::vector<int>> heldBy;  // a pair's smaller id -> the subdomains holding it
    for (int k = 0; k < 4; ++k) {
        fs::path const folder = c_.path() / ("processor" + std::to_string(k)) / last;
        auto const part = dem::vtkio::readParticles(folder / "particles.vtp").particles;
        for (dem::Index i = 0; i < part.size(); ++i) {
            dem::GrainId const g = part.id[static_cast<std::size_t>(i)];
            EXPECT_TRUE(subdomainOf.emplace(g, k).second) << "grain " << g << " in two subdomains";
            Eigen::Vector3d const r = box.wrap(part.position.col(i));
            int const column = r.x() < period / 2 ? 0 : 1, row = r.y() < period / 2 ? 0 : 1;
            EXPECT_EQ(column + 2 * row, k) << "grain " << g << " at " << r.transpose();
        }
        auto const mine = dem::vtkio::readContactsFrame(folder / "contacts.vtp").contacts;
        for (auto const& ids : mine.ids) {
            EXPECT_TRUE(seenPairs.insert(std::minmax(ids[0], ids[1])).second);
            heldBy[std::min(ids[0], ids[1])].push_back(k);
        }
    }
    for (auto const& [smaller, holders] : heldBy) {
        for (int const k : holders) EXPECT_EQ(subdomainOf.at(smaller), k) << "the pairs of grain " << smaller;
    }

    // The ghosts each subdomain would need, against a count of our own: the grains of the other
    // subdomains whose periodic distance (x and y) to its quarter of the box is below the
    // interaction range plus skin, 2 R + d_rupt + skin = 1.6 + 0.16 + 0.16 mm.
    double const reach = 2 * 0.0008 + 0.1 * 1.6e-3 + 0.1 * 2 * 0.0008;
    auto const periodicGap = [](double x, double lo, double hi) {
        double const into = std::fmod(std::fmod(x - lo, period) + period, period);  // x - lo wrapped into [0, L)
        if (into < hi - lo) return 0.0;
        return std::min(into - (hi - lo), period - into);
    };
    for (int k = 0; k < 4; ++k) {
        double const x0 = (k % 2) * period / 2, y0 = (k / 2) * period / 2;
        long ghosts = 0;
        for (dem::Index i = 0; i < original.particles.size(); ++i) {
            if (subdomainOf.at(original.particles.id[static_cast<std::size_t>(i)]) == k) continue;
            double const gx = periodicGap(original.particles.position(0, i), x0, x0 + period / 2);
            double const gy = periodicGap(original.particles.position(1, i), y0, y0 + period / 2);
            if (gx * gx + gy * gy < reach * reach) ++ghosts;
        }
        auto const place = dem::caseio::Dictionary::read(c_.path() / ("processor" + std::to_string(k)) / "constant" / "decomposition");
        EXPECT_EQ(place.integer("ghosts"), ghosts) << "subdomain " << k;
        EXPECT_GT(ghosts, 0);
    }
    EXPECT_EQ(subdomainOf.size(), where.size());
    EXPECT_EQ(seenPairs.size(), static_cast<std::size_t>(pairs.size()));

    // Reconstructed, with the original moved aside: the same values, bit for bit.
    fs::rename(c_.path() / last, c_.path() / "original");
    std::string const said = run("reconstructCase", c_.path(), "-latestTime");
    EXPECT_NE(said.find("reconstructed 1 time folder"), std::string::npos) << said;
    auto const back = dem::vtkio::readParticles(c_.path() / last / "particles.vtp");
    EXPECT_EQ(back.info.time, original.info.time);
    EXPECT_EQ(back.info.step, original.info.step);
    EXPECT_EQ(back.info.originStep, original.info.originStep);
    EXPECT_EQ(back.hasForces, original.hasForces);
    ASSERT_EQ(back.particles.size(), original.particles.size());
    for (dem::Index i = 0; i < back.particles.size(); ++i) {
        dem::GrainId const g = back.particles.id[static_cast<std::size_t>(i)];
        dem::Index const j = where.at(g);
        auto const& a = back.particles;
        auto const& b = original.particles;
        EXPECT_TRUE(a.position.col(i) == b.position.col(j) && a.velocity.col(i) == b.velocity.col(j) &&
                    a.angularVelocity.col(i) == b.angularVelocity.col(j) && a.force.col(i) == b.force.col(j) &&
                    a.torque.col(i) == b.torque.col(j) && a.radius[i] == b.radius[j] &&
                    a.fixed[static_cast<std::size_t>(i)] == b.fixed[static_cast<std::size_t>(j)])
            << "grain " << g;
    }
    auto const backPairs = dem::vtkio::readContactsFrame(c_.path() / last / "contacts.vtp").contacts;
    ASSERT_EQ(backPairs.size(), pairs.size());
    std::map<std::pair<dem::GrainId, dem::GrainId>, dem::Index> pairRow;
    for (dem::Index q = 0; q < pairs.size(); ++q) pairRow[std::minmax(pairs.ids[q][0], pairs.ids[q][1])] = q;
    for (dem::Index q = 0; q < backPairs.size(); ++q) {
        dem::Index const r = pairRow.at(std::minmax(backPairs.ids[q][0], backPairs.ids[q][1]));
        EXPECT_TRUE(backPairs.tangentialSpring.col(q) == pairs.tangentialSpring.col(r) &&
                    backPairs.tangentialForce.col(q) == pairs.tangentialForce.col(r) &&
                    backPairs.normalForce[q] == pairs.normalForce[r] && backPairs.bridge[q] == pairs.bridge[r]);
    }

    // A run from the reconstructed folder follows a run from the original one, bit for bit.
    TemporaryCase other("decompositionOriginal");
    copyChute(other.path());
    fs::remove_all(other.path() / "0");
    fs::copy(c_.path() / "original", other.path() / last);
    fs::remove_all(c_.path() / "processor0");  // not needed below
    for (fs::path const& root : {c_.path(), other.path()}) {
        setEnd(root, "0.004");
        fs::remove_all(root / "postProcessing");
        run("wetFlowSolver", root, "-quiet");
    }
    ASSERT_EQ(latest(c_.path()), latest(other.path()));
    auto const a = dem::vtkio::readParticles(c_.path() / latest(c_.path()) / "particles.vtp").particles;
    auto const b = dem::vtkio::readParticles(other.path() / latest(other.path()) / "particles.vtp").particles;
    auto const rows = rowsById(b);
    ASSERT_EQ(a.size(), b.size());
    for (dem::Index i = 0; i < a.size(); ++i) {
        dem::Index const j = rows.at(a.id[static_cast<std::size_t>(i)]);
        EXPECT_TRUE(a.position.col(i) == b.position.col(j) && a.velocity.col(i) == b.velocity.col(j)) << a.id[i];
    }
}

TEST(DecompositionGhosts, AHandMadeLayoutNeedsTheGhostsCountedByHand) {
    // A periodic 10 x 10 box cut 2 x 2 (regions 5 wide), reach 1.
    dem::app::Decomposition cut;
    cut.subdomains = 4;
    cut.n = {2, 2};
    cut.width = {5.0, 5.0};
    dem::Box const box{10.0, 10.0};
    std::vector<Eigen::Vector3d> const at = {
        {0.5, 2.5, 0},   // 0: 0.5 from region 1 across the seam x = 0
        {4.5, 4.5, 0},   // 0: 0.5 from regions 1 and 2, 0.71 from region 3's corner
        {4.2, 4.2, 0},   // 0: 0.8 from regions 1 and 2, 1.13 from region 3's corner: not its ghost
        {2.5, 2.5, 0},   // 0: nobody's ghost
        {4.05, 2.5, 0},  // 0: 0.95 from region 1
        {9.9, 9.9, 0}};  // 3: 0.1 from regions 1 and 2 across a seam, 0.14 from region 0 across both
    dem::ParticleArrays grains;
    grains.resize(static_cast<dem::Index>(at.size()));
    for (std::size_t k = 0; k < at.size(); ++k) {
        grains.position.col(static_cast<dem::Index>(k)) = at[k];
        grains.id[k] = static_cast<dem::GrainId>(k);
    }
    auto const counted = dem::app::countGhosts(cut, grains, box, 1.0);
    EXPECT_EQ(counted.own, (std::vector<dem::Index>{5, 0, 0, 1}));
    EXPECT_EQ(counted.ghosts, (std::vector<dem::Index>{1, 5, 3, 1}));
    EXPECT_EQ(counted.sources, (std::vector<int>{1, 2, 2, 1}));
}

TEST_F(Decomposition, ADecompositionThatCannotWorkIsRefusedAndNothingIsWritten) {
    struct Bad {
        std::string dict, message;
    };
    for (Bad const& bad : {Bad{"numberOfSubdomains 3;\nmethod simple;\nn (2 2 1);\n", "is not nx ny = 2 x 2"},
                           Bad{"numberOfSubdomains 4;\nmethod simple;\nn (4 1 1);\n", "narrower than the interaction range"},
                           Bad{"numberOfSubdomains 2;\nmethod simple;\nn (1 1 2);\n", "third count must be 1"},
                           Bad{"numberOfSubdomains 2;\nmethod scotch;\nn (2 1 1);\n", "simple"},
                           Bad{"numberOfSubdomains 2;\nmethod simple;\nn (2.5 1 1);\n", "whole counts"}}) {
        writeDecomposition(c_.path(), bad.dict);
        std::string const said = run("decomposeCase", c_.path(), "", 1);
        EXPECT_NE(said.find("system/decomposeParDict"), std::string::npos) << said;
        EXPECT_NE(said.find(bad.message), std::string::npos) << said;
        EXPECT_FALSE(fs::exists(c_.path() / "processor0")) << bad.dict;
    }
    // Done once, a second decomposition needs -force; with it, fewer subdomains replace the old.
    writeDecomposition(c_.path(), "numberOfSubdomains 4;\nmethod simple;\nn (2 2 1);\n");
    run("decomposeCase", c_.path());
    EXPECT_NE(run("decomposeCase", c_.path(), "", 1).find("-force"), std::string::npos);
    writeDecomposition(c_.path(), "numberOfSubdomains 2;\nmethod simple;\nn (2 1 1);\n");
    run("decomposeCase", c_.path(), "-force");
    EXPECT_TRUE(fs::exists(c_.path() / "processor1" / last / "particles.vtp"));
    EXPECT_FALSE(fs::exists(c_.path() / "processor2"));
}

TEST_F(Decomposition, AReconstructionFromIncompleteProcessorFoldersIsRefused) {
    run("decomposeCase", c_.path(), "-time 0.0015:");
    fs::remove_all(c_.path() / last);
    fs::remove_all(c_.path() / "processor2" / last);
    std::string said = run("reconstructCase", c_.path(), "", 1);
    EXPECT_NE(said.find("processor2/" + last + ": missing"), std::string::npos) << said;
    EXPECT_FALSE(fs::exists(c_.path() / last));
    fs::remove_all(c_.path() / "processor1");
    said = run("reconstructCase", c_.path(), "", 1);
    EXPECT_NE(said.find("processor1: missing"), std::string::npos) << said;
    writeDecomposition(c_.path(), "numberOfSubdomains 2;\nmethod simple;\nn (2 1 1);\n");
    fs::copy(c_.path() / "processor0", c_.path() / "processor1", fs::copy_options::recursive);
    said = run("reconstructCase", c_.path(), "", 1);
    EXPECT_NE(said.find("does not match the 4 processor folders"), std::string::npos) << said;
}

}  // namespace
