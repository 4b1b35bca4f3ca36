// Bad cases the corpus (data/corpus.txt) cannot express, since they are made of the file system
// rather than of a file's text: FIFOs, links to endless devices, a read-only case, a full disk.
// Each, run as a user would run the application, must end within the time limit with exit 1,
// one line on stderr naming the file, and the case as it was (for the read-only case and the full
// disk: no partial time folder and no changed file).

#include "RobustnessSupport.hpp"

#include <cerrno>
#include <cstring>
#include <sys/mount.h>
#include <sys/stat.h>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;
using dem::test::Outcome;
using dem::test::snapshot;
using dem::test::TemporaryCase;

/// A copy of data/wetChute (27 wet grains on a slope, ascii), with the demo's
/// dictionaries of the analysis applications.
void copyTutorial(fs::path const& to) {
    fs::path const from = fs::path(DEM_TEST_DATA_DIR) / "wetChute";
    for (char const* part : {"system", "constant", "0"}) fs::copy(from / part, to / part, fs::copy_options::recursive);
    for (char const* dict : {"layerProfileDict", "forcePdfDict"}) {
        fs::copy(fs::path(DEM_SOURCE_DIR) / "tutorials" / "demo" / "system" / dict, to / "system" / dict);
    }
}

void expectOneLineNaming(Outcome const& o, std::string const& named, std::string const& what) {
    EXPECT_EQ(o.status, 1) << o.err << o.out;
    EXPECT_EQ(std::count(o.err.begin(), o.err.end(), '\n'), 1) << o.err;
    EXPECT_NE(o.err.find(named), std::string::npos) << "'" << named << "' not in: " << o.err;
    EXPECT_NE(o.err.find(what), std::string::npos) << "'" << what << "' not in: " << o.err;
    EXPECT_EQ(o.err.find("internal error"), std::string::npos) << o.err;
}

/// The input files that a FIFO or a device link may stand for, with the application reading it.
struct Input {
    std::string application, file;
};
std::vector<Input> const inputs = {{"wetFlowSolver", "system/controlDict"},
                                   {"wetFlowSolver", "constant/granularProperties"},
                                   {"wetFlowSolver", "0/particles.vtp"},
                                   {"layerProfile", "0/particles.vtp"},
                                   {"forcePdf", "0/contacts.vtp"}};

/// Each input in turn replaced by what `make` puts at its path: the run must end at once with one
/// line naming the file and saying `what`, and leave the case as it was.
template <class Make>
void expectEachInputRefused(std::string const& name, Make&& make, std::string const& what) {
    for (auto const& input : inputs) {
        SCOPED_TRACE(input.application + " " + input.file);
        TemporaryCase c(name);
        copyTutorial(c.path());
        fs::remove(c.path() / input.file);
        make(c.path() / input.file);
        auto const before = snapshot(c.path());
        Outcome const o = dem::test::runOnCase(input.application, c.path(), "", 20);
        expectOneLineNaming(o, fs::path(input.file).filename().string(), what);
        EXPECT_EQ(snapshot(c.path()), before);
    }
}

TEST(FileSystemCases, AFifoIsRefusedAtOnceNotWaitedOn) {
    expectEachInputRefused(
        "fifo", [](fs::path const& at) { ASSERT_EQ(::mkfifo(at.c_str(), 0644), 0) << std::strerror(errno); }, "FIFO");
}

TEST(FileSystemCases, ALinkToAnEndlessDeviceIsRefusedNotRead) {
    expectEachInputRefused(
        "devzero", [](fs::path const& at) { fs::create_symlink("/dev/zero", at); }, "character device");
}

TEST(FileSystemCases, ADanglingLinkIsNamedAsSuch) {
    TemporaryCase c("dangling");
    copyTutorial(c.path());
    fs::remove(c.path() / "constant" / "gravity");
    fs::create_symlink(c.path() / "nowhere", c.path() / "constant" / "gravity");
    Outcome const o = dem::test::runOnCase("wetFlowSolver", c.path());
    expectOneLineNaming(o, "constant/gravity", "a link to a file that does not exist");
}

/// Makes `folder` unwritable for this process: chmod for a user; for root, whom permissions do
/// not stop, the immutable attribute (chattr +i). False where neither works.
bool makeUnwritable(fs::path const& folder) {
    if (::geteuid() != 0) {
        fs::permissions(folder, fs::perms::owner_write | fs::perms::group_write | fs::perms::others_write,
                        fs::perm_options::remove);
        return true;
    }
    return std::system(("chattr +i '" + folder.string() + "' 2>/dev/null").c_str()) == 0;
}

void makeWritable(fs::path const& folder) {
    if (::geteuid() == 0) (void)std::system(("chattr -i '" + folder.string() + "' 2>/dev/null").c_str());
    fs::permissions(folder, fs::perms::owner_all, fs::perm_options::add);
}

TEST(FileSystemCases, AReadOnlyCaseIsTheUsersToFixAndLosesNothing) {
    TemporaryCase c("readonly");
    copyTutorial(c.path());
    if (!makeUnwritable(c.path())) GTEST_SKIP() << "neither chmod nor chattr can make a folder unwritable here";
    auto const before = snapshot(c.path());
    Outcome const o = dem::test::runOnCase("wetFlowSolver", c.path());
    makeWritable(c.path());
    // "Permission denied" (chmod) or "Operation not permitted" (chattr).
    expectOneLineNaming(o, c.path().string(), ::geteuid() == 0 ? "not permitted" : "Permission denied");
    EXPECT_EQ(snapshot(c.path()), before);
}

TEST(FileSystemCases, AFullDiskStopsWithOneLineAndNoPartialTimeFolder) {
    if (::geteuid() != 0) GTEST_SKIP() << "mounting a small file system needs root";
    TemporaryCase c("fulldisk");
    // 96 KiB (tmpfs counts whole pages): the dictionaries and the first of the two time folders
    // fit, the second runs out of room half-way.
    if (::mount("tmpfs", c.path().c_str(), "tmpfs", 0, "size=96k") != 0) {
        GTEST_SKIP() << "cannot mount a tmpfs here: " << std::strerror(errno);
    }
    struct Unmount {
        fs::path path;
        ~Unmount() { ::umount(path.c_str()); }
    } const unmount{c.path()};
    copyTutorial(c.path());
    std::string const filler(40 * 1024, 'x');
    dem::test::writeText(c.path() / "filler", filler);
    Outcome const o = dem::test::runOnCase("wetFlowSolver", c.path());
    EXPECT_TRUE(fs::exists(c.path() / "6e-06" / "particles.vtp")) << "the first time folder was not written";
    EXPECT_EQ(o.status, 1) << o.err << o.out;
    EXPECT_NE(o.err.find("No space left on device"), std::string::npos) << o.err;
    EXPECT_EQ(std::count(o.err.begin(), o.err.end(), '\n'), 1) << o.err;
    // Every time folder written is whole: each has its particles.vtp, and no staging folder is left.
    for (auto const& entry : fs::directory_iterator(c.path())) {
        std::string const name = entry.path().filename().string();
        EXPECT_NE(name.front(), '.') << "a staging folder was left: " << name;
        if (entry.is_directory() && name != "system" && name != "constant" && name != "postProcessing") {
            EXPECT_TRUE(fs::exists(entry.path() / "particles.vtp")) << name;
        }
    }
}

}  // namespace
