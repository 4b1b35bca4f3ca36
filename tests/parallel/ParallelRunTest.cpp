// mpirun -np N wetFlowSolver -parallel on a wet flow of 2,064 grains (the demo tutorial's state at
// t = 0.048 s), run as a user runs it: decomposeCase, mpirun, reconstructCase, against the serial
// run of the same case. One rank gives the serial bits; 2, 3 and 4 ranks (oversubscribed) the
// serial contact network after 100 steps within 1e-9 of each array's largest value; a flow that
// carries every grain across the subdomains' seams keeps grains, masses, pairs and bridges, and
// the serial state; a restart from the processor folders gives the uninterrupted run's bits; bad
// input stops every rank with one message and writes nothing.

#include "../applications/ApplicationTestSupport.hpp"

#include "dem/caseio/CaseDirectory.hpp"
#include "dem/post/PlainTable.hpp"
#include "dem/vtkio/ContactFile.hpp"
#include "dem/vtkio/ParticleFile.hpp"

#include <cmath>
#include <iostream>
#include <map>
#include <regex>
#include <set>

namespace {

namespace fs = std::filesystem;
using dem::test::readText;
using dem::test::runApplication;
using dem::test::TemporaryCase;
using dem::test::writeText;

fs::path const flow = fs::path(DEM_SOURCE_DIR) / "tests" / "parallel" / "data" / "wetFlow";
fs::path const compare = fs::path(DEM_SOURCE_DIR) / "tests" / "parallel" / "compareFrames.py";
std::string const start = "0.048";

void copyFlow(fs::path const& to) {
    for (char const* part : {"system", "constant", "0.048"}) fs::copy(flow / part, to / part, fs::copy_options::recursive);
}

/// A shell command's exit status and output.
dem::test::CommandResult shell(std::string const& command) {
    fs::path const log = fs::temp_directory_path() / ("dem-test-" + std::to_string(::getpid()) + "-shell.log");
    int const raw = std::system((command + " > '" + log.string() + "' 2>&1").c_str());
    std::string output = readText(log);
    fs::remove(log);
    return {WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw), output};
}

std::string run(std::string const& application, fs::path const& root, std::string const& options = "", int expected = 0) {
    auto const r = runApplication(application, "-case " + root.string() + " " + options);
    EXPECT_EQ(r.status, expected) << application << " " << options << ":\n" << r.output;
    return r.output;
}

/// mpirun -np n wetFlowSolver -parallel, one thread a rank, with Open MPI's switches for root
/// (CI) and for more ranks than cores; killed after 10 minutes, so that a hang fails.
dem::test::CommandResult runParallel(int n, fs::path const& root, std::string const& options = "") {
    return runApplication("wetFlowSolver", "-parallel -case " + root.string() + " -quiet " + options,
                          "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMP_NUM_THREADS=1 timeout 600 mpirun -np " +
                              std::to_string(n) + " --oversubscribe --bind-to none");
}

void setControl(fs::path const& root, std::string const& key, std::string const& value) {
    std::string control = readText(root / "system" / "controlDict");
    control = std::regex_replace(control, std::regex("\n" + key + "[^;]*;"), "\n" + key + " " + value + ";");
    writeText(root / "system" / "controlDict", control);
}

/// endTime `steps` steps after the start, a time folder every `every` steps.
void setSteps(fs::path const& root, int steps, int every) {
    double const dt = 1.2e-7;
    char text[64];
    std::snprintf(text, sizeof text, "%.10g", 0.048 + steps * dt);
    setControl(root, "endTime", text);
    setControl(root, "writeControl", "timeStep");
    setControl(root, "writeInterval", std::to_string(every));
}

void decompose(fs::path const& root, int nx, int ny, std::string const& options = "") {
    writeText(root / "system" / "decomposeParDict", "numberOfSubdomains " + std::to_string(nx * ny) + ";\nmethod simple;\nn (" +
                                                        std::to_string(nx) + " " + std::to_string(ny) + " 1);\n");
    run("decomposeCase", root, options);
}

/// decomposeCase into nx x ny, mpirun on as many ranks, reconstructCase: the way every parallel
/// run here is made.
::testing::AssertionResult runDecomposed(fs::path const& root, int nx, int ny, std::string const& reconstruct = "") {
    decompose(root, nx, ny);
    auto const r = runParallel(nx * ny, root);
    if (r.status != 0) return ::testing::AssertionFailure() << "mpirun exit " << r.status << ":\n" << r.output;
    run("reconstructCase", root, reconstruct);
    return ::testing::AssertionSuccess();
}

std::string latest(fs::path const& root) { return dem::caseio::CaseDirectory(root).latestTime()->name; }

/// compareFrames.py's verdict on two time folders (bit for bit where tolerance is 0); forces may
/// differ by forceFloor newtons besides (compareFrames.py --force-floor).
void expectSameFrames(fs::path const& a, fs::path const& b, double tolerance, double forceFloor = 0.0) {
    std::string options = a.string() + " " + b.string();
    auto const option = [&options](char const* name, double value) {
        if (value <= 0.0) return;
        std::ostringstream t;
        t << value;
        options += std::string(" ") + name + " " + t.str();
    };
    option("--relative", tolerance);
    option("--force-floor", forceFloor);
    auto const r = shell("/usr/bin/python3 " + compare.string() + " " + options);
    std::cout << r.output;  // the largest differences, for the record
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("OK"), std::string::npos) << r.output;
}

/// The forces' floor of agreement after a few hundred steps on other numbers of ranks: the ranks
/// sum each grain's forces in another order, so after 200 steps the positions differ by a few
/// ulps (5e-18 m, 3 ulps, in an AVX2 build; 8.7e-18 m, 5 ulps, in a portable one), which the 1e6
/// N/m contacts turn into some 5e-12 N, 3e-8 of the largest force. The floor: 8 ulps of a 1.5 cm
/// position times k_n, 1.4e-11 N; a lost spring or bridge would differ by its own force, 1e-5 N
/// and more.
double roundOffForce() {
    double const ulp = std::nextafter(0.0145, 1.0) - 0.0145;
    return 8.0 * ulp * 1e6;
}

class ParallelRun : public ::testing::Test {
protected:
    void SetUp() override {
        copyFlow(serial_.path());
        copyFlow(parallel_.path());
    }
    TemporaryCase serial_{"parallel-serial"};
    TemporaryCase parallel_{"parallel-ranks"};
};

TEST_F(ParallelRun, OneRankGivesTheSerialRunsBits) {
    for (auto const& c : {serial_.path(), parallel_.path()}) setSteps(c, 100, 50);
    run("wetFlowSolver", serial_.path(), "-quiet");
    ASSERT_TRUE(runDecomposed(parallel_.path(), 1, 1));
    std::string const end = latest(serial_.path());
    EXPECT_EQ(latest(parallel_.path()), end);
    expectSameFrames(serial_.path() / end, parallel_.path() / end, 0.0);
    // energy.dat is the serial one, value for value.
    EXPECT_EQ(readText(serial_.path() / "postProcessing" / "energy" / "energy.dat"),
              readText(parallel_.path() / "postProcessing" / "energy" / "energy.dat"));
}

TEST_F(ParallelRun, TwoThreeAndFourRanksAndTwoOfTwoThreadsGiveTheSerialContactNetworkAfter100Steps) {
    setSteps(serial_.path(), 100, 100);
    run("wetFlowSolver", serial_.path(), "-quiet");
    std::string const end = latest(serial_.path());
    for (auto const& [nx, ny] : {std::pair{2, 1}, std::pair{3, 1}, std::pair{2, 2}}) {
        SCOPED_TRACE(std::to_string(nx) + " x " + std::to_string(ny) + " subdomains");
        TemporaryCase c{"parallel-" + std::to_string(nx) + std::to_string(ny)};
        copyFlow(c.path());
        setSteps(c.path(), 100, 100);
        ASSERT_TRUE(runDecomposed(c.path(), nx, ny));
        expectSameFrames(serial_.path() / end, c.path() / end, 1e-9);
    }
    // MPI + OpenMP: two ranks of two threads each.
    TemporaryCase c{"parallel-hybrid"};
    copyFlow(c.path());
    setSteps(c.path(), 100, 100);
    setControl(c.path(), "writeContacts", "yes;\nthreads 2");
    ASSERT_TRUE(runDecomposed(c.path(), 2, 1));
    expectSameFrames(serial_.path() / end, c.path() / end, 1e-9);
}

TEST_F(ParallelRun, RollingResistanceGivesTheSerialStateOnTwoRanks) {
    // rollingModel epsd2: the rolling torques go with their pairs from rank to rank (PairHistory)
    // and into each rank's contacts.vtp; the reconstructed end is the serial one to round-off.
    for (auto const& c : {serial_.path(), parallel_.path()}) {
        writeText(c / "constant" / "granularProperties",
                  readText(c / "constant" / "granularProperties") + "rollingModel epsd2;\nrollingFriction 0.1;\n");
        setSteps(c, 100, 100);
    }
    run("wetFlowSolver", serial_.path(), "-quiet");
    ASSERT_TRUE(runDecomposed(parallel_.path(), 2, 1));
    std::string const end = latest(serial_.path());
    auto const contacts = dem::vtkio::readContacts(parallel_.path() / end / "contacts.vtp");
    ASSERT_TRUE(contacts.rolling);
    int torques = 0;
    for (dem::Index k = 0; k < contacts.size(); ++k) torques += contacts.rollingTorque.col(k).norm() > 0.0 ? 1 : 0;
    EXPECT_GT(torques, 100);
    expectSameFrames(serial_.path() / end, parallel_.path() / end, 1e-9);
}

/// The flow without its base and gravity, every grain sent along x at 10 m/s (a Galilean copy
/// of the same contact dynamics): in 200 steps each grain moves 0.24 mm, a quarter of a
/// diameter, and the grains within that of a seam cross it with their springs and bridges. (Over
/// longer runs the released pile's collisions amplify the ranks' last-bit differences, as any
/// change of summation order's: the comparison at 1e-9 holds over a few hundred steps.)
void driftAcrossTheSeams(fs::path const& root) {
    fs::path const folder = root / start;
    auto frame = dem::vtkio::readParticles(folder / "particles.vtp");
    auto const& all = frame.particles;
    std::vector<dem::Index> mobile;
    for (dem::Index i = 0; i < all.size(); ++i) {
        if (all.fixed[static_cast<std::size_t>(i)] == 0) mobile.push_back(i);
    }
    dem::ParticleArrays p;
    p.resize(static_cast<dem::Index>(mobile.size()));
    for (std::size_t k = 0; k < mobile.size(); ++k) {
        auto const i = mobile[k];
        auto const K = static_cast<dem::Index>(k);
        p.position.col(K) = all.position.col(i);
        p.velocity.col(K) = all.velocity.col(i) + Eigen::Vector3d(10.0, 0.0, 0.0);
        p.angularVelocity.col(K) = all.angularVelocity.col(i);
        p.radius[K] = all.radius[i];
        p.id[k] = all.id[static_cast<std::size_t>(i)];
    }
    auto const contacts = dem::vtkio::readContactsFrame(folder / "contacts.vtp").contacts;
    std::vector<dem::Index> kept;
    for (dem::Index k = 0; k < contacts.size(); ++k) {
        auto const& ids = contacts.ids[static_cast<std::size_t>(k)];
        if (p.find(ids[0]) >= 0 && p.find(ids[1]) >= 0) kept.push_back(k);
    }
    dem::ContactArrays c;
    c.resize(static_cast<dem::Index>(kept.size()));
    for (std::size_t k = 0; k < kept.size(); ++k) {
        auto const q = kept[k];
        auto const K = static_cast<dem::Index>(k);
        c.ids[k] = contacts.ids[static_cast<std::size_t>(q)];
        c.normalForce[K] = contacts.normalForce[q];
        c.tangentialForce.col(K) = contacts.tangentialForce.col(q);
        c.tangentialSpring.col(K) = contacts.tangentialSpring.col(q);
        c.bridge[k] = contacts.bridge[static_cast<std::size_t>(q)];
    }
    fs::remove_all(folder);
    fs::create_directories(folder);
    dem::vtkio::FrameInfo info = frame.info;
    dem::vtkio::writeParticles(folder / "particles.vtp", p, info, dem::vtkio::WriteFormat::binary, false);
    dem::Box box;
    box.periodX = 0.013427478092714768;
    box.periodY = 0.01336584288988063;
    dem::vtkio::writeContacts(folder / "contacts.vtp", c, p, box, info, dem::vtkio::WriteFormat::binary);
    std::string gravity = readText(root / "constant" / "gravity");
    gravity = std::regex_replace(gravity, std::regex("\ng [^;]*;"), "\ng 0;");
    writeText(root / "constant" / "gravity", gravity);
}

struct Census {
    std::map<dem::GrainId, double> radius;
    std::set<std::pair<dem::GrainId, dem::GrainId>> pairs;
    long bridges = 0;
};

Census census(fs::path const& folder) {
    Census c;
    auto const p = dem::vtkio::readParticles(folder / "particles.vtp").particles;
    for (dem::Index i = 0; i < p.size(); ++i) c.radius[p.id[static_cast<std::size_t>(i)]] = p.radius[i];
    auto const pairs = dem::vtkio::readContactsFrame(folder / "contacts.vtp").contacts;
    for (dem::Index k = 0; k < pairs.size(); ++k) {
        auto const& ids = pairs.ids[static_cast<std::size_t>(k)];
        c.pairs.insert({std::min(ids[0], ids[1]), std::max(ids[0], ids[1])});
        c.bridges += pairs.bridge[static_cast<std::size_t>(k)];
    }
    return c;
}

/// postProcessing/energy/energy.dat of a case.
dem::post::PlainTable energyRows(fs::path const& root) {
    return dem::post::readPlainTable(root / "postProcessing" / "energy" / "energy.dat", "energy.dat");
}

/// The ids of a processor folder's time.
std::set<dem::GrainId> idsIn(fs::path const& folder) {
    auto const p = dem::vtkio::readParticles(folder / "particles.vtp").particles;
    return {p.id.begin(), p.id.end()};
}

TEST_F(ParallelRun, GrainsCrossingTheSeamsKeepTheirHistoryAndTheSerialState) {
    for (auto const& c : {serial_.path(), parallel_.path()}) {
        driftAcrossTheSeams(c);
        setSteps(c, 200, 100);
    }
    Census const before = census(serial_.path() / start);
    ASSERT_GT(before.bridges, 1000);
    run("wetFlowSolver", serial_.path(), "-quiet");
    decompose(parallel_.path(), 3, 1);
    std::vector<std::set<dem::GrainId>> own;
    for (int k = 0; k < 3; ++k) own.push_back(idsIn(parallel_.path() / ("processor" + std::to_string(k)) / start));
    auto const r = runParallel(3, parallel_.path());
    ASSERT_EQ(r.status, 0) << r.output;
    std::string const end = latest(serial_.path());
    // Grains moved from one subdomain to the next: those that a processor folder gained.
    std::size_t moved = 0;
    for (int k = 0; k < 3; ++k) {
        for (auto const id : idsIn(parallel_.path() / ("processor" + std::to_string(k)) / end)) {
            moved += own[static_cast<std::size_t>(k)].count(id) == 0 ? 1 : 0;
        }
    }
    EXPECT_GT(moved, 50u) << "too few grains crossed a seam to test migration";
    std::cout << moved << " grains changed subdomain\n";
    run("reconstructCase", parallel_.path());
    Census const after = census(parallel_.path() / end), serial = census(serial_.path() / end);
    EXPECT_EQ(after.radius, before.radius);  // every grain once, its size (and mass) its own
    EXPECT_EQ(after.pairs, serial.pairs);
    EXPECT_EQ(after.bridges, serial.bridges);
    expectSameFrames(serial_.path() / end, parallel_.path() / end, 1e-9, roundOffForce());
    // energy.dat's sums over all ranks: the serial ones to its 10 digits, the same number of rows.
    auto const a = energyRows(serial_.path()).rows, b = energyRows(parallel_.path()).rows;
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t k = 0; k < a.size(); ++k) {
        ASSERT_EQ(a[k].size(), b[k].size());
        for (std::size_t j = 0; j < a[k].size(); ++j) EXPECT_NEAR(a[k][j], b[k][j], 1e-8 * std::abs(a[k][j])) << "row " << k;
    }
}

TEST_F(ParallelRun, TenThousandStepsKeepEveryGrainAndBridgeAndTheSerialMeans) {
    for (auto const& c : {serial_.path(), parallel_.path()}) setSteps(c, 10000, 5000);
    run("wetFlowSolver", serial_.path(), "-quiet");
    ASSERT_TRUE(runDecomposed(parallel_.path(), 2, 2));
    std::string const end = latest(serial_.path());
    Census const before = census(parallel_.path() / start), after = census(parallel_.path() / end);
    EXPECT_EQ(after.radius, before.radius);  // every grain once, with its size (and mass)
    // The bridges of the last frame, each once, are those the last energy row counted.
    auto const table = energyRows(parallel_.path());
    auto const& rows = table.rows;
    auto const serialRows = energyRows(serial_.path()).rows;
    ASSERT_EQ(rows.size(), serialRows.size());
    EXPECT_EQ(static_cast<double>(after.bridges), rows.back()[table.column("bridges")]);
    // KE*, contacts and bridges over the run: the serial run's means within two standard
    // deviations of the serial samples.
    for (std::size_t column : {table.column("normalizedKE"), table.column("contacts"), table.column("bridges")}) {
        double mean = 0.0, serialMean = 0.0, squares = 0.0;
        for (std::size_t k = 0; k < rows.size(); ++k) {
            mean += rows[k][column];
            serialMean += serialRows[k][column];
            squares += serialRows[k][column] * serialRows[k][column];
        }
        auto const n = static_cast<double>(rows.size());
        mean /= n;
        serialMean /= n;
        double const sigma = std::sqrt(std::max(0.0, squares / n - serialMean * serialMean));
        EXPECT_LE(std::abs(mean - serialMean), 2.0 * sigma + 1e-12 * std::abs(serialMean)) << "energy.dat column " << column;
    }
}

TEST_F(ParallelRun, RestartFromTheProcessorFoldersIsBitForBit) {
    setSteps(parallel_.path(), 400, 200);
    decompose(parallel_.path(), 2, 1);
    fs::copy(parallel_.path(), serial_.path(), fs::copy_options::recursive | fs::copy_options::overwrite_existing);
    auto r = runParallel(2, parallel_.path());
    ASSERT_EQ(r.status, 0) << r.output;
    // The same run stopped halfway and resumed.
    setSteps(serial_.path(), 200, 200);
    r = runParallel(2, serial_.path());
    ASSERT_EQ(r.status, 0) << r.output;
    setSteps(serial_.path(), 400, 200);
    r = runParallel(2, serial_.path());
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("Starting from time folder 0.048024"), std::string::npos) << r.output;
    std::string const end = latest(parallel_.path() / "processor0");
    for (int k = 0; k < 2; ++k) {
        fs::path const p = fs::path("processor" + std::to_string(k)) / end;
        expectSameFrames(parallel_.path() / p, serial_.path() / p, 0.0);
    }
    // ParaView's view of the run: the top-level collections list each frame's pieces.
    std::string const pvd = readText(parallel_.path() / "particles.pvd");
    EXPECT_NE(pvd.find("parallel/" + end + "/particles.pvtp"), std::string::npos) << pvd;
    std::string const pvtp = readText(parallel_.path() / "parallel" / end / "particles.pvtp");
    EXPECT_NE(pvtp.find("../../processor1/" + end + "/particles.vtp"), std::string::npos) << pvtp;
    auto const read = shell("/usr/bin/python3 -c \"import vtk; r = vtk.vtkXMLPPolyDataReader(); r.SetFileName('" +
                                         (parallel_.path() / "parallel" / end / "particles.pvtp").string() +
                                         "'); r.Update(); print('points', r.GetOutput().GetNumberOfPoints())\"");
    EXPECT_NE(read.output.find("points 2064"), std::string::npos) << read.output;
}

TEST_F(ParallelRun, AReconstructedRunResumesSeriallyAndOnAnotherNumberOfRanks) {
    setSteps(parallel_.path(), 100, 100);
    ASSERT_TRUE(runDecomposed(parallel_.path(), 2, 1, "-latestTime"));
    fs::remove_all(serial_.path());
    fs::copy(parallel_.path(), serial_.path(), fs::copy_options::recursive);
    for (auto const& c : {serial_.path(), parallel_.path()}) setSteps(c, 200, 100);
    run("wetFlowSolver", serial_.path(), "-quiet");
    decompose(parallel_.path(), 2, 2, "-latestTime -force");
    auto const r = runParallel(4, parallel_.path());
    ASSERT_EQ(r.status, 0) << r.output;
    run("reconstructCase", parallel_.path(), "-latestTime");
    std::string const end = latest(serial_.path());
    expectSameFrames(serial_.path() / end, parallel_.path() / end, 1e-9, roundOffForce());
}

/// The case's files, names and sizes, to show that a refused run wrote nothing.
std::map<std::string, std::uintmax_t> listing(fs::path const& root) {
    std::map<std::string, std::uintmax_t> files;
    for (auto const& e : fs::recursive_directory_iterator(root)) {
        files[fs::relative(e.path(), root).string()] = e.is_regular_file() ? e.file_size() : 0;
    }
    return files;
}

void expectRefused(fs::path const& root, int ranks, std::string const& message) {
    auto const before = listing(root);
    auto const r = runParallel(ranks, root);
    EXPECT_NE(r.status, 0) << r.output;
    EXPECT_NE(r.output.find(message), std::string::npos) << r.output;
    // One message, from one rank.
    std::size_t count = 0;
    for (std::size_t at = r.output.find("wetFlowSolver: error"); at != std::string::npos;
         at = r.output.find("wetFlowSolver: error", at + 1)) {
        ++count;
    }
    EXPECT_EQ(count, 1u) << r.output;
    EXPECT_EQ(listing(root), before) << "a refused run wrote or removed files";
}

TEST_F(ParallelRun, BadInputStopsEveryRankWithOneMessageAndWritesNothing) {
    setSteps(parallel_.path(), 100, 100);
    decompose(parallel_.path(), 2, 1);
    expectRefused(parallel_.path(), 3, "'numberOfSubdomains' 2 but the run has 3 ranks");
    fs::rename(parallel_.path() / "processor1", parallel_.path() / "elsewhere");
    expectRefused(parallel_.path(), 2, "processor1: missing; decompose the case first");
    fs::rename(parallel_.path() / "elsewhere", parallel_.path() / "processor1");
    fs::create_directories(parallel_.path() / "processor1" / "0.05");
    fs::copy(parallel_.path() / "processor1" / start, parallel_.path() / "processor1" / "0.05", fs::copy_options::recursive);
    expectRefused(parallel_.path(), 2, "processor1: starts from time 0.05, processor0 from 0.048");
    fs::remove_all(parallel_.path() / "processor1" / "0.05");
    // The dictionary changed after decomposing: the folders' grains are not where it puts them.
    writeText(parallel_.path() / "system" / "decomposeParDict", "numberOfSubdomains 2;\nmethod simple;\nn (1 2 1);\n");
    expectRefused(parallel_.path(), 2, "lies outside subdomain");
}

}  // namespace
