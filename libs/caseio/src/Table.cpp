#include "dem/caseio/Table.hpp"

#include "dem/caseio/AtomicFile.hpp"
#include "dem/caseio/InputError.hpp"

#include "NumberText.hpp"

#include <cerrno>
#include <cmath>
#include <iterator>
#include <sstream>
#include <stdexcept>
#include <system_error>

namespace dem::caseio {

namespace fs = std::filesystem;

namespace {

/// Significant digits of the numbers in a table (docs/user/case-format.md: %.10g).
constexpr int tableDigits = 10;

std::string headerLine(std::vector<std::string> const& columns)
{
    std::string line = "#";
    for (std::string const& column : columns) {
        line += " " + column;
    }
    return line;
}

std::string rowLine(std::vector<double> const& row, std::size_t columns)
{
    if (row.size() != columns) {
        throw std::invalid_argument("a table row has " + std::to_string(row.size()) +
                                    " numbers for " + std::to_string(columns) + " columns");
    }
    std::string line;
    for (std::size_t i = 0; i < row.size(); ++i) {
        if (i > 0) {
            line += ' ';
        }
        line += detail::generalText(row[i], tableDigits);
    }
    return line;
}

}  // namespace

void writeTable(fs::path const& file, std::vector<std::string> const& columns,
                std::vector<std::vector<double>> const& rows)
{
    std::string content = headerLine(columns) + "\n";
    for (std::vector<double> const& row : rows) {
        content += rowLine(row, columns.size()) + "\n";
    }
    writeFileAtomically(file, content);
}

TableAppender::TableAppender(fs::path file, std::vector<std::string> columns)
    : file_(std::move(file)), columns_(std::move(columns))
{
    if (file_.has_parent_path()) {
        fs::create_directories(file_.parent_path());
    }
    std::error_code ec;
    auto const isEmpty = [&] { return !fs::exists(file_, ec) || fs::file_size(file_, ec) == 0; };
    if (!isEmpty()) {
        // The header first (where it is whole: one cut short by a kill is rewritten below): a
        // table of other columns is the user's, and stays as it is.
        std::ifstream in(file_);
        std::string firstLine;
        std::getline(in, firstLine);
        if (!in.eof() && firstLine != headerLine(columns_)) {
            throw InputError(file_.string() + ": has the columns '" + firstLine +
                             "' where '" + headerLine(columns_) +
                             "' was expected; move the file away to start a new one");
        }
        in.close();
        dropUnfinishedLastRow();
    }
    bool const isNew = isEmpty();
    open();
    if (isNew) {
        out_ << headerLine(columns_) << '\n' << std::flush;
    }
}

void TableAppender::open()
{
    out_.close();
    out_.clear();
    out_.open(file_, std::ios::app);
    if (!out_) {
        throw std::system_error(errno, std::generic_category(),
                                "cannot open '" + file_.string() + "' for appending");
    }
}

void TableAppender::dropUnfinishedLastRow()
{
    std::ifstream in(file_, std::ios::binary);
    std::string content{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    in.close();
    if (content.empty() || content.back() == '\n') {
        return;
    }
    std::size_t const lastNewline = content.rfind('\n');
    content.erase(lastNewline == std::string::npos ? 0 : lastNewline + 1);
    writeFileAtomically(file_, content);
}

void TableAppender::discardRowsAfter(double firstColumnValue)
{
    out_.close();
    std::ifstream in(file_);
    std::string content;
    std::string line;
    double const limit = firstColumnValue + 1e-9 * std::abs(firstColumnValue);
    while (std::getline(in, line)) {
        if (!line.empty() && line.front() != '#') {
            std::istringstream row(line);
            double first = 0.0;
            if (row >> first && first > limit) {
                continue;
            }
        }
        content += line + "\n";
    }
    in.close();
    writeFileAtomically(file_, content);
    open();
}

void TableAppender::append(std::vector<double> const& row)
{
    out_ << rowLine(row, columns_.size()) << '\n' << std::flush;
    if (!out_) {
        throw std::system_error(errno, std::generic_category(),
                                "cannot append to '" + file_.string() + "'");
    }
}

}  // namespace dem::caseio
