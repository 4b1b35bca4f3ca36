// Writing dictionaries as OpenFOAM files: the FoamFile header and the entries, indented.

#include "dem/caseio/AtomicFile.hpp"
#include "dem/caseio/Dictionary.hpp"

namespace dem::caseio {

namespace {

/// Keywords are padded to this width, as OpenFOAM writes them.
constexpr std::size_t keywordWidth = 16;

std::string padded(std::string const& keyword)
{
    return keyword.size() < keywordWidth ? keyword + std::string(keywordWidth - keyword.size(), ' ')
                                         : keyword + ' ';
}

std::string const rule =
    "// ************************************************************************* //\n";

}  // namespace

void Dictionary::writeEntries(std::string& out, int depth) const
{
    std::string const indent(static_cast<std::size_t>(4 * depth), ' ');
    for (std::size_t i = 0; i < entries_.size(); ++i) {
        Entry const& entry = entries_[i];
        if (entry.isSubDictionary()) {
            if (i > 0) {
                out += '\n';
            }
            out += indent + entry.keyword + '\n' + indent + "{\n";
            entry.subDictionary.front().writeEntries(out, depth + 1);
            out += indent + "}\n";
            if (i + 1 < entries_.size()) {
                out += '\n';
            }
        } else {
            out += indent + padded(entry.keyword) + spell(entry.value) + ";\n";
        }
    }
}

std::string Dictionary::toString(std::string const& objectName, std::string const& location) const
{
    Dictionary header;
    header.setTokens("version", {{Token::Kind::word, "2.0", 0}});
    header.set("format", "ascii");
    header.set("class", "dictionary");
    if (!location.empty()) {
        header.setTokens("location", {{Token::Kind::string, location, 0}});
    }
    header.set("object", objectName);

    std::string out = "/*--------------------------------*- C++ -*----------------------------------*\\\n"
                      "  wetGranular DEM toolkit\n"
                      "\\*---------------------------------------------------------------------------*/\n"
                      "FoamFile\n{\n";
    header.writeEntries(out, 1);
    out += "}\n" + rule + "\n";
    writeEntries(out, 0);
    out += "\n" + rule;
    return out;
}

void Dictionary::write(std::filesystem::path const& file, std::string const& objectName,
                       std::string const& location) const
{
    writeFileAtomically(file, toString(objectName, location));
}

}  // namespace dem::caseio
