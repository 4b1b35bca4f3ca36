// caseDict's work (CaseDict.hpp): DictionaryText for the edit, checkCaseFile for the check, an
// atomic write for the file.

#include "dem/tools/CaseDict.hpp"

#include "dem/caseio/AtomicFile.hpp"
#include "dem/caseio/DictionaryText.hpp"
#include "dem/caseio/InputError.hpp"
#include "dem/tools/CaseFileCheck.hpp"

#include <ostream>

namespace dem::tools {

namespace fs = std::filesystem;
using caseio::InputError;

std::string caseRelativeFile(std::string const& file)
{
    fs::path const p = fs::path(file).lexically_normal();
    if (file.empty() || p.is_absolute() || p.empty() || *p.begin() == ".." || p == ".") {
        throw InputError("'" + file + "' is not a file of the case: give it relative to the case folder (-case), e.g. "
                         "constant/capillaryProperties");
    }
    return p.generic_string();
}

int runCaseDict(fs::path const& caseDir, CaseDictRequest const& request, std::ostream& out, std::ostream& log)
{
    using Action = CaseDictRequest::Action;
    std::string const relative = caseRelativeFile(request.file);
    if (!fs::is_directory(caseDir)) throw InputError("case '" + caseDir.string() + "' is not a directory");
    fs::path const file = caseDir / relative;
    caseio::DictionaryText text = caseio::DictionaryText::read(file, relative);
    std::string const& entry = request.entry;
    bool const edits = request.action == Action::set || request.action == Action::add || request.action == Action::remove;
    if ((edits || request.action == Action::value) && entry.empty()) {
        throw InputError("-set, -add, -remove and -value act on one keyword: give it with -entry");
    }
    switch (request.action) {
    case Action::print:
        if (entry.empty()) {
            out << text.text();
        } else if (text.isSubDict(entry)) {
            out << entry << "\n{\n" << text.value(entry) << "\n}\n";
        } else {
            std::string const value = text.value(entry);
            out << entry << " " << value << ";\n";
        }
        return 0;
    case Action::value:
        out << text.value(entry) << "\n";
        return 0;
    case Action::keywords:
        for (std::string const& k : text.keywords(entry)) out << k << "\n";
        return 0;
    default: break;
    }
    try {
        if (request.action == Action::set) text.set(entry, request.newValue);
        if (request.action == Action::add) text.add(entry, request.newValue);
        if (request.action == Action::remove) text.remove(entry);
        std::vector<std::string> keys;
        if (request.action != Action::remove) keys.push_back(entry);
        checkEditedCaseFile(caseDir, relative, text.text(), keys, "caseDict", log);
    } catch (InputError const& e) {
        throw InputError(std::string(e.what()) + ": not written");
    }
    caseio::writeFileAtomically(file, text.text());
    return 0;
}

}  // namespace dem::tools
