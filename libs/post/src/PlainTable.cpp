#include "dem/post/PlainTable.hpp"

#include "dem/caseio/InputError.hpp"
#include "dem/caseio/InputFile.hpp"

#include <charconv>
#include <cmath>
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

void PlainTable::requireFinite(std::string const& wanted) const {
    std::size_t const c = column(wanted);
    for (std::size_t k = 0; k < rows.size(); ++k) {
        if (!std::isfinite(rows[k][c])) {
            std::ostringstream m;
            m << name << ":" << lines[k] << ": " << wanted << " is " << rows[k][c] << " (expected a finite number)";
            throw InputError(m.str());
        }
    }
}

void PlainTable::requireNonDecreasing(std::string const& wanted) const {
    std::size_t const c = column(wanted);
    for (std::size_t k = 1; k < rows.size(); ++k) {
        if (rows[k][c] < rows[k - 1][c]) {
            std::ostringstream m;
            m.precision(10);
            m << name << ":" << lines[k] << ": " << wanted << " " << rows[k][c] << " is below the row before (" << rows[k - 1][c]
              << ", line " << lines[k - 1] << "): the rows must be in order of " << wanted;
            throw InputError(m.str());
        }
    }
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
    std::string const text = caseio::readInputFile(file, t.name, caseio::largestInputFile, "a table");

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
        t.lines.push_back(lineNumber);
    }
    if (t.columns.empty()) throw InputError(t.name + ": empty table (no '# ' header line)");
    return t;
}

}  // namespace dem::post
