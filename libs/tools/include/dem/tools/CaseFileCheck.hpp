#pragma once
/// \file CaseFileCheck.hpp
/// A case file's content checked by the reader of the application that reads it, before it is
/// written (caseDict, parameterStudy; docs/user/caseDict.md): the same refusals and the same
/// messages as the application would give on its next run.

#include <filesystem>
#include <string>
#include <vector>

namespace dem::tools {

/// The case files whose every keyword an application checks, relative to the case
/// ("constant/capillaryProperties", "system/controlDict", ...).
std::vector<std::string> checkedCaseFiles();

/// What checkCaseFile found short of a refusal.
struct CaseFileCheck {
    bool checked = false;  ///< false: no application checks this file's keywords; it was only parsed
    std::string warnings;  ///< the reader's warnings, one per line ("Warning: ...: unknown keyword ...")
    std::string note;      ///< a check that could not be made ("" when none), one line
};

/// Checks `text` as the new content of case file `relative` of the case `caseDir`: the file's
/// reader runs on a scratch copy of the case's system/ and constant/ dictionaries in which that
/// file holds `text`, so checks that involve other files (the grains' <d> for a bridge volume, kn
/// for a packing) see the case as it would be. InputError, with the application's message, for
/// what its application would refuse; a file no reader knows must still parse.
CaseFileCheck checkCaseFile(std::filesystem::path const& caseDir, std::string const& relative, std::string const& text);

/// checkCaseFile for an edit that set or added the entries `keys` ("roughness", "compaction/walls"),
/// refusing as well a keyword the file's reader does not know (the application would only warn
/// and ignore it: "constant/capillaryProperties:9: unknown keyword 'roughnes'; did you mean
/// 'roughness'? (its application would ignore it)"). Notes go to `log`, prefixed `application`.
void checkEditedCaseFile(std::filesystem::path const& caseDir, std::string const& relative, std::string const& text,
                         std::vector<std::string> const& keys, std::string const& application, std::ostream& log);

}  // namespace dem::tools
