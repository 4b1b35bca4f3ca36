#include "dem/app/InstructionSet.hpp"

#include "dem/caseio/InputError.hpp"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <string_view>
#include <system_error>
#include <vector>

#include <unistd.h>

namespace dem::app {

namespace {

namespace fs = std::filesystem;

/// The name of what this executable was compiled for, as DEM_INSTRUCTION_SET takes it.
std::string ownName() {
#if defined(DEM_INSTRUCTION_SET_LEVEL)
    return DEM_INSTRUCTION_SET_LEVEL;  // a level's variant (bin/<level>/)
#elif defined(DEM_NATIVE_BUILD)
    return "native";
#else
    return "baseline";
#endif
}

/// The vector lanes the pair loop and the integrator take in this executable (dem/simd/Lanes.hpp,
/// dem/simd/InstructionSet.hpp).
char const* lanesDescription() {
#if defined(__AVX512F__) && defined(__AVX512VL__)
    return "AVX-512, 8 doubles a lane";
#elif defined(__AVX2__) && defined(__FMA__)
    return "AVX2 and FMA, 4 doubles a lane";
#elif defined(__AVX__)
    return "AVX, 4 doubles a lane";
#elif defined(__SSE2__)
    return "SSE2, 2 doubles a lane";
#else
    return "the compiler's default target";
#endif
}

/// Why a portable build's executable runs its baseline after all (for the report).
std::string& baselineReason() {
    static std::string reason;
    return reason;
}

#ifdef DEM_INSTRUCTION_SET_VARIANTS
/// The levels built beside this executable, best first.
std::vector<std::string> builtLevels() {
    std::vector<std::string> levels;
    std::string_view all = DEM_INSTRUCTION_SET_VARIANTS;  // "x86-64-v4,x86-64-v3"
    while (!all.empty()) {
        auto const comma = all.find(',');
        levels.emplace_back(all.substr(0, comma));
        all = comma == std::string_view::npos ? std::string_view{} : all.substr(comma + 1);
    }
    return levels;
}

/// Whether this processor (and its operating system) runs a level's instructions.
bool processorRuns(std::string const& level) {
    __builtin_cpu_init();
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ >= 12
    if (level == "x86-64-v3") return __builtin_cpu_supports("x86-64-v3");
    if (level == "x86-64-v4") return __builtin_cpu_supports("x86-64-v4");
#else
    bool const v3 = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") && __builtin_cpu_supports("bmi") &&
                    __builtin_cpu_supports("bmi2") && __builtin_cpu_supports("f16c") && __builtin_cpu_supports("popcnt") &&
                    __builtin_cpu_supports("sse4.2");
    if (level == "x86-64-v3") return v3;
    if (level == "x86-64-v4") {
        return v3 && __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw") &&
               __builtin_cpu_supports("avx512cd") && __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512vl");
    }
#endif
    return false;
}

char const* levelContents(std::string const& level) {
    if (level == "x86-64-v3") return "AVX2, FMA";
    if (level == "x86-64-v4") return "AVX-512";
    return "";
}

/// The levels built, as a list for messages.
std::string levelList() {
    std::string list;
    for (auto const& level : builtLevels()) list += (list.empty() ? "" : ", ") + level;
    return list;
}

/// DEM_INSTRUCTION_SET's valid values in this build.
std::string choices() { return "best, baseline, " + levelList(); }

[[noreturn]] void enter(fs::path const& variant, char* argv[]) {
    ::execv(variant.c_str(), argv);
    int const error = errno;
    throw caseio::InputError("DEM_INSTRUCTION_SET: cannot start " + variant.string() + ": " + std::strerror(error));
}
#endif

}  // namespace

std::string instructionSetDescription() {
    std::string text = ownName() + " (" + lanesDescription() + ")";
    if (!baselineReason().empty()) text += "; " + baselineReason();
    return text;
}

void enterInstructionSet([[maybe_unused]] std::string const& application, [[maybe_unused]] char* argv[]) {
    char const* const set = std::getenv("DEM_INSTRUCTION_SET");
    std::string const asked = set == nullptr || *set == '\0' ? "best" : set;
#ifdef DEM_INSTRUCTION_SET_VARIANTS
    auto const levels = builtLevels();
    bool known = asked == "best" || asked == "baseline";
    for (auto const& level : levels) known = known || asked == level;
    if (!known) {
        throw caseio::InputError("DEM_INSTRUCTION_SET=" + asked + ": expected one of " + choices() +
                                 " (the x86-64 levels this build made)");
    }
    if (asked == "baseline") return;
    std::error_code error;
    fs::path const self = fs::read_symlink("/proc/self/exe", error);
    if (error) {
        if (asked != "best") throw caseio::InputError("DEM_INSTRUCTION_SET=" + asked + ": cannot find this executable (/proc/self/exe)");
        baselineReason() = "the variants were not looked for (no /proc/self/exe)";
        return;
    }
    std::string missing;
    for (auto const& level : levels) {
        if (asked != "best" && asked != level) continue;
        if (!processorRuns(level)) {
            if (asked == level) {
                throw caseio::InputError("DEM_INSTRUCTION_SET=" + asked + ": this processor does not run " + level + " (" +
                                         levelContents(level) + "); valid choices: " + choices());
            }
            continue;
        }
        fs::path const variant = self.parent_path() / level / self.filename();
        if (::access(variant.c_str(), X_OK) == 0) enter(variant, argv);
        if (asked == level) {
            throw caseio::InputError("DEM_INSTRUCTION_SET=" + asked + ": no executable " + variant.string() +
                                     " (the build made none, or it was moved)");
        }
        missing += (missing.empty() ? "" : ", ") + variant.string();
    }
    baselineReason() = missing.empty() ? "this processor runs none of " + levelList()
                                       : "not found: " + missing;
#else
    if (asked != "best" && asked != ownName()) {
#if defined(DEM_INSTRUCTION_SET_LEVEL)
        std::string const what = "is the " + ownName() + " variant of a portable build (bin/" + application + " chooses)";
#elif defined(DEM_NATIVE_BUILD)
        std::string const what = "was built for this machine alone (-march=native; a portable build, -DDEM_NATIVE=OFF, chooses "
                                 "between x86-64-v3 and x86-64-v4 at run time)";
#else
        std::string const what = "was built without variants (DEM_INSTRUCTION_SET_VARIANTS empty)";
#endif
        throw caseio::InputError("DEM_INSTRUCTION_SET=" + asked + ": expected best or " + ownName() + ": this " + application +
                                 " " + what);
    }
#endif
}

}  // namespace dem::app
