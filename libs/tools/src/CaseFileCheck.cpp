// A case file's new content checked by its application's reader, on a scratch copy of the case's
// dictionaries (CaseFileCheck.hpp).

#include "dem/tools/CaseFileCheck.hpp"

#include "dem/app/BaseGlueRun.hpp"
#include "dem/app/CaseSettings.hpp"
#include "dem/app/PackingRun.hpp"
#include "dem/caseio/AtomicFile.hpp"
#include "dem/caseio/CaseDirectory.hpp"
#include "dem/caseio/InputError.hpp"
#include "dem/core/SampleMeans.hpp"
#include "dem/post/ForcePdfSettings.hpp"
#include "dem/post/LayerProfileSettings.hpp"
#include "dem/post/SteadyStateOutput.hpp"
#include "dem/vtkio/ParticleFile.hpp"

#include <unistd.h>

#include <atomic>
#include <functional>
#include <map>
#include <ostream>
#include <sstream>

namespace dem::tools {

namespace fs = std::filesystem;
using caseio::CaseDirectory;

namespace {

/// The number-mean diameter of the case's mobile grains: from its latest time folder, else from
/// constant/packing; nullopt when the case has no grains yet.
std::optional<double> caseMeanDiameter(CaseDirectory const& run)
{
    std::vector<fs::path> candidates;
    try {
        if (auto const latest = run.latestTime()) candidates.push_back(latest->path / "particles.vtp");
    } catch (caseio::InputError const&) {
    }
    candidates.push_back(run.constantDir() / "packing" / "particles.vtp");
    for (fs::path const& file : candidates) {
        std::error_code ec;
        if (!fs::is_regular_file(file, ec)) continue;
        try {
            return sampleMeans(vtkio::readParticles(file).particles).meanDiameter;
        } catch (std::exception const&) {
        }
    }
    return std::nullopt;
}

using Reader = std::function<void(CaseDirectory const& scratch, CaseDirectory const& original, std::ostream& log,
                                  std::string& note)>;

std::map<std::string, Reader> const& readers()
{
    static std::map<std::string, Reader> const table = {
        {"system/controlDict", [](auto const& s, auto const&, auto& log, auto&) { (void)app::readControl(s, log); }},
        {"constant/granularProperties",
         [](auto const& s, auto const&, auto& log, auto&) { (void)app::readGranularProperties(s, log); }},
        {"constant/capillaryProperties",
         [](auto const& s, auto const& original, auto& log, auto& note) {
             std::optional<double> const d = caseMeanDiameter(original);
             if (!d) {
                 note = "the case has no grains yet (no time folder, no constant/packing): the bridge volume was not "
                        "checked against <d>^3";
             }
             (void)app::readCapillaryProperties(s, d.value_or(1.0), log);
         }},
        {"constant/gravity", [](auto const& s, auto const&, auto& log, auto&) { (void)app::readGravity(s, log); }},
        {"constant/domain", [](auto const& s, auto const&, auto& log, auto&) { (void)app::readDomain(s, log); }},
        {"system/packGeneratorDict",
         [](auto const& s, auto const&, auto& log, auto&) { app::checkPackGeneratorDict(s, log); }},
        {"system/baseGlueDict", [](auto const& s, auto const&, auto& log, auto&) { app::checkBaseGlueDict(s, log); }},
        {"system/layerProfileDict",
         [](auto const& s, auto const&, auto& log, auto&) {
             (void)post::readLayerProfileSettings(s.systemDict("layerProfileDict"), log);
         }},
        {"system/forcePdfDict",
         [](auto const& s, auto const&, auto& log, auto&) {
             (void)post::readForcePdfSettings(s.systemDict("forcePdfDict"), log);
         }},
        {"system/steadyStateDict",
         [](auto const& s, auto const&, auto& log, auto&) {
             (void)post::readSteadyStateDict(s.systemDict("steadyStateDict"), log);
         }},
    };
    return table;
}

/// A scratch folder removed with everything in it when it goes out of scope.
class ScratchCase {
public:
    ScratchCase()
    {
        static std::atomic<int> counter{0};
        root_ = fs::temp_directory_path() / ("caseDict." + std::to_string(::getpid()) + "." + std::to_string(counter++));
        fs::remove_all(root_);
        fs::create_directories(root_ / "system");
        fs::create_directories(root_ / "constant");
    }
    ~ScratchCase()
    {
        std::error_code ec;
        fs::remove_all(root_, ec);
    }
    ScratchCase(ScratchCase const&) = delete;
    ScratchCase& operator=(ScratchCase const&) = delete;
    fs::path const& root() const { return root_; }

private:
    fs::path root_;
};

}  // namespace

std::vector<std::string> checkedCaseFiles()
{
    std::vector<std::string> out;
    for (auto const& [file, reader] : readers()) out.push_back(file);
    return out;
}

CaseFileCheck checkCaseFile(fs::path const& caseDir, std::string const& relative, std::string const& text)
{
    CaseFileCheck result;
    (void)caseio::Dictionary::parse(text, relative);
    auto const reader = readers().find(relative);
    if (reader == readers().end()) return result;
    result.checked = true;
    ScratchCase scratch;
    for (char const* folder : {"system", "constant"}) {
        std::error_code ec;
        for (auto const& entry : fs::directory_iterator(caseDir / folder, ec)) {
            if (entry.is_regular_file()) fs::copy_file(entry.path(), scratch.root() / folder / entry.path().filename());
        }
    }
    caseio::writeFileAtomically(scratch.root() / relative, text);
    CaseDirectory const original(caseDir);
    CaseDirectory const copy(scratch.root());
    std::ostringstream log;
    reader->second(copy, original, log, result.note);
    result.warnings = log.str();
    return result;
}

void checkEditedCaseFile(fs::path const& caseDir, std::string const& relative, std::string const& text,
                         std::vector<std::string> const& keys, std::string const& application, std::ostream& log)
{
    CaseFileCheck const check = checkCaseFile(caseDir, relative, text);
    for (std::string const& path : keys) {
        std::string const key = path.substr(path.rfind('/') + 1);
        std::istringstream lines(check.warnings);
        for (std::string line; std::getline(lines, line);) {
            if (line.find("unknown keyword '" + key + "'") == std::string::npos) continue;
            std::size_t const at = line.find(relative);
            throw caseio::InputError((at == std::string::npos ? line : line.substr(at)) + " (its application would ignore it)");
        }
    }
    // What the application would still warn about (entries the edit did not touch).
    std::istringstream lines(check.warnings);
    for (std::string line; std::getline(lines, line);) {
        if (line.starts_with("Warning:")) log << application << ": note: the application would say: " << line << "\n";
    }
    if (!check.checked) {
        log << application << ": note: no application checks the keywords of " << relative
            << "; the edit was checked as a dictionary only\n";
    }
    if (!check.note.empty()) log << application << ": note: " << check.note << "\n";
}

}  // namespace dem::tools
