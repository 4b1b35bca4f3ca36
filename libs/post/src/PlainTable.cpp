#include "dem/post/PlainTable.hpp"

#include "dem/caseio/InputError.hpp"

#include <charconv>
#include <fstream>
#include <sstream>

namespace dem::post {

using caseio::InputError;

std::size_t PlainTable::column(std::string const& wanted) const {
    for (std::size_t i = 0; i < columns.size(); ++i) {
        if (columns[i] == wanted) return i;
    }
    std::string all;
    for (auto const& c : columns) all += (all.empty() ? "" : " ") + c;
    throw InputError(name + ": no column '" + wanted + "'; columns: " + all);
}

namespace {

bool parseNumber(std::string const& word, double& value) {
    char const* const end = word.data() + word.size();
    auto const [ptr, ec] = std::from_chars(word.data(), end, value);
    return ec == std::errc() && ptr == end;
}

}  // namespace

PlainTable readPlainTable(std::filesystem::path const& file, std::string const& displayName) {
    PlainTable t;
    t.name = displayName.empty() ? file.string() : displayName;
    std::ifstream in(file, std::ios::binary);
    if (!in) throw InputError(t.name + ": cannot open file");
    std::stringstream buffer;
    buffer << in.rdbuf();
    std::string const text = buffer.str();

    std::size_t position = 0;
    int lineNumber = 0;
    while (position < text.size()) {
        std::size_t const end = text.find('\n', position);
        if (end == std::string::npos) break;  // an unfinished last row
        std::string const line = text.substr(position, end - position);
        position = end + 1;
        ++lineNumber;
        std::istringstream words(line);
        if (lineNumber == 1) {
            std::string hash;
            words >> hash;
            if (hash != "#") throw InputError(t.name + ":1: expected '# ' and the column names, found '" + line + "'");
            for (std::string c; words >> c;) t.columns.push_back(c);
            if (t.columns.empty()) throw InputError(t.name + ":1: no column names after '#'");
            continue;
        }
        std::vector<double> row;
        for (std::string w; words >> w;) {
            double v = 0.0;
            if (!parseNumber(w, v)) {
                throw InputError(t.name + ":" + std::to_string(lineNumber) + ": expected a number, found '" + w + "'");
            }
            row.push_back(v);
        }
        if (row.empty()) continue;
        if (row.size() != t.columns.size()) {
            throw InputError(t.name + ":" + std::to_string(lineNumber) + ": " + std::to_string(row.size()) +
                             " numbers for " + std::to_string(t.columns.size()) + " columns");
        }
        t.rows.push_back(std::move(row));
    }
    if (t.columns.empty()) throw InputError(t.name + ": empty table (no '# ' header line)");
    return t;
}

}  // namespace dem::post
