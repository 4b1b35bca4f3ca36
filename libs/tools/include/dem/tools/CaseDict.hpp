#pragma once
/// \file CaseDict.hpp
/// caseDict's work (docs/user/caseDict.md): one keyword of a case dictionary read, set, added or
/// removed from a script, the rest of the file kept as written, every edit checked by the reader of
/// the application that reads the file and written atomically.

#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>

namespace dem::tools {

struct CaseDictRequest {
    std::string file;                 ///< relative to the case: "constant/capillaryProperties"
    std::string entry;                ///< "roughness", "compaction/walls"; empty: the whole file
    enum class Action { print, value, keywords, set, add, remove } action = Action::print;
    std::string newValue;             ///< for set and add
};

/// Carries out `request` on the case `caseDir`: prints what was asked for on `out` (print:
/// `entry value;` or the whole file; value: the value alone; keywords: one per line), or edits the
/// file. An edit is checked (checkCaseFile) and refused, with the file untouched, when the
/// application would refuse it or would not know the keyword it sets or adds; notes on `log`.
/// InputError for every refusal. Returns 0.
int runCaseDict(std::filesystem::path const& caseDir, CaseDictRequest const& request, std::ostream& out,
                std::ostream& log);

/// The case file `file` names, as a path relative to the case ("./constant//gravity" is
/// "constant/gravity"); InputError for an absolute path or one that leaves the case.
std::string caseRelativeFile(std::string const& file);

}  // namespace dem::tools
