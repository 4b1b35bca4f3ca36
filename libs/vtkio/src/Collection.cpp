#include "dem/vtkio/Collection.hpp"

#include "NumberText.hpp"

#include "dem/caseio/AtomicFile.hpp"

#include <algorithm>
#include <string_view>
#include <system_error>

namespace dem::vtkio {

namespace {

/// Text safe inside a double-quoted XML attribute.
std::string xmlAttribute(std::string_view text) {
    std::string out;
    out.reserve(text.size());
    for (char ch : text) {
        switch (ch) {
            case '&': out += "&amp;"; break;
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;
            case '"': out += "&quot;"; break;
            case '\'': out += "&apos;"; break;
            default: out += ch;
        }
    }
    return out;
}

}  // namespace

void writeCollection(std::filesystem::path const& pvdFile,
                     std::vector<std::pair<double, std::string>> const& entries) {
    std::string xml =
        "<?xml version=\"1.0\"?>\n"
        "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
        "  <Collection>\n";
    for (auto const& [time, file] : entries) {
        xml += "    <DataSet timestep=\"" + detail::shortestText(time) +
               "\" group=\"\" part=\"0\" file=\"" + xmlAttribute(file) + "\"/>\n";
    }
    xml += "  </Collection>\n</VTKFile>\n";
    caseio::writeFileAtomically(pvdFile, xml);
}

void updateCollections(std::filesystem::path const& caseRoot,
                       std::vector<std::pair<double, std::string>> const& timeFolders) {
    auto folders = timeFolders;
    std::stable_sort(folders.begin(), folders.end(),
                     [](auto const& a, auto const& b) { return a.first < b.first; });
    for (std::string const name : {"particles", "contacts"}) {
        std::string const vtp = name + ".vtp";
        std::vector<std::pair<double, std::string>> entries;
        for (auto const& [time, folder] : folders) {
            std::error_code error;
            if (std::filesystem::is_regular_file(caseRoot / folder / vtp, error)) {
                entries.emplace_back(time, folder + "/" + vtp);
            } else if (std::filesystem::is_regular_file(caseRoot / folder / (name + ".pvtp"), error)) {
                entries.emplace_back(time, folder + "/" + name + ".pvtp");  // a parallel run's pieces
            }
        }
        std::filesystem::path const pvd = caseRoot / (name + ".pvd");
        if (entries.empty()) {
            std::error_code ignored;
            std::filesystem::remove(pvd, ignored);
        } else {
            writeCollection(pvd, entries);
        }
    }
}

}  // namespace dem::vtkio
