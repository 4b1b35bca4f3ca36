#include "dem/caseio/TimeSelection.hpp"

#include "dem/caseio/InputError.hpp"

#include "NumberText.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace dem::caseio {

namespace {

/// Times closer than this, relatively, are the same time: a folder name keeps 6 significant
/// digits, far coarser than 1e-9, while the printed and the parsed value of one name may differ
/// in the last bits.
constexpr double relativeTolerance = 1e-9;

double toleranceAt(double t)
{
    return relativeTolerance * std::abs(t);
}

bool sameTime(double a, double b)
{
    return std::abs(a - b) <= relativeTolerance * std::max(std::abs(a), std::abs(b));
}

std::string_view trimmed(std::string_view text)
{
    auto const isSpace = [](char c) { return c == ' ' || c == '\t'; };
    while (!text.empty() && isSpace(text.front())) {
        text.remove_prefix(1);
    }
    while (!text.empty() && isSpace(text.back())) {
        text.remove_suffix(1);
    }
    return text;
}

[[noreturn]] void badItem(std::string_view list, std::string_view item)
{
    throw InputError("-time '" + std::string(list) + "': '" + std::string(item) +
                     "' is not a time value or range (expected e.g. 0.1, 0.2:0.5, :0.3 or 0.5:)");
}

}  // namespace

std::string listTimeNames(std::vector<TimeFolder> const& folders)
{
    constexpr std::size_t shownAtEachEnd = 5;
    std::string out;
    auto const append = [&](std::size_t i) { out += (out.empty() ? "" : ", ") + folders[i].name; };
    if (folders.size() <= 2 * shownAtEachEnd + 2) {
        for (std::size_t i = 0; i < folders.size(); ++i) {
            append(i);
        }
        return out;
    }
    for (std::size_t i = 0; i < shownAtEachEnd; ++i) {
        append(i);
    }
    out += ", ...";
    for (std::size_t i = folders.size() - shownAtEachEnd; i < folders.size(); ++i) {
        append(i);
    }
    return out + " (" + std::to_string(folders.size()) + " folders)";
}

TimeSelection TimeSelection::latest()
{
    TimeSelection selection;
    selection.latestTime_ = true;
    return selection;
}

TimeSelection& TimeSelection::withLatestTime(bool latestTime)
{
    latestTime_ = latestTime;
    return *this;
}

TimeSelection::Item TimeSelection::parseItem(std::string_view item, std::string_view list)
{
    if (item.empty()) {
        throw InputError("-time '" + std::string(list) +
                         "': empty item; separate values and ranges by single commas, "
                         "e.g. 0.1,0.2:0.5");
    }
    auto const bound = [&](std::string_view text, double openEnd) {
        text = trimmed(text);
        if (text.empty()) {
            return openEnd;
        }
        detail::ParsedReal const parsed = detail::parseReal(text);
        if (parsed.status != detail::NumberStatus::ok) {
            badItem(list, item);
        }
        return parsed.value;
    };
    Item parsed;
    parsed.text = std::string(item);
    std::size_t const colon = item.find(':');
    if (colon == std::string_view::npos) {
        if (detail::parseReal(item).status != detail::NumberStatus::ok) {
            badItem(list, item);
        }
        parsed.from = parsed.to = detail::parseReal(item).value;
        return parsed;
    }
    if (item.find(':', colon + 1) != std::string_view::npos) {
        badItem(list, item);
    }
    constexpr double infinity = std::numeric_limits<double>::infinity();
    parsed.isRange = true;
    parsed.from = bound(item.substr(0, colon), -infinity);
    parsed.to = bound(item.substr(colon + 1), infinity);
    if (parsed.from > parsed.to) {
        throw InputError("-time '" + std::string(list) + "': the range '" + parsed.text +
                         "' is empty: it starts after it ends");
    }
    return parsed;
}

TimeSelection TimeSelection::parse(std::string_view list, bool latestTime)
{
    TimeSelection selection;
    selection.text_ = std::string(list);
    selection.latestTime_ = latestTime;
    if (trimmed(list).empty()) {
        throw InputError("-time '" + std::string(list) +
                         "': no values or ranges given (expected e.g. 0.1,0.2:0.5)");
    }
    std::size_t start = 0;
    while (true) {
        std::size_t const comma = list.find(',', start);
        std::string_view const item =
            trimmed(list.substr(start, comma == std::string_view::npos ? list.npos : comma - start));
        selection.items_.push_back(parseItem(item, list));
        if (comma == std::string_view::npos) {
            break;
        }
        start = comma + 1;
    }
    return selection;
}

std::vector<TimeFolder> TimeSelection::apply(std::vector<TimeFolder> const& available) const
{
    std::vector<TimeFolder> sorted = available;
    std::stable_sort(sorted.begin(), sorted.end(),
                     [](TimeFolder const& a, TimeFolder const& b) { return a.value < b.value; });
    if (sorted.empty()) {
        throw InputError(text_.empty() ? std::string("the case has no time folders")
                                       : "-time '" + text_ + "' selects no time folder: the "
                                                             "case has no time folders");
    }
    if (selectsAll()) {
        return sorted;
    }

    std::vector<bool> selected(sorted.size(), false);
    for (Item const& item : items_) {
        bool matched = false;
        for (std::size_t i = 0; i < sorted.size(); ++i) {
            double const t = sorted[i].value;
            bool const inside = item.isRange ? t >= item.from - toleranceAt(item.from) &&
                                                   t <= item.to + toleranceAt(item.to)
                                             : sameTime(t, item.from);
            if (inside) {
                selected[i] = true;
                matched = true;
            }
        }
        if (!item.isRange && !matched) {
            throw InputError("-time '" + text_ + "': no time folder " + item.text + "; available: " +
                             listTimeNames(sorted));
        }
    }
    if (latestTime_) {
        selected.back() = true;
    }

    std::vector<TimeFolder> result;
    for (std::size_t i = 0; i < sorted.size(); ++i) {
        if (selected[i]) {
            result.push_back(sorted[i]);
        }
    }
    if (result.empty()) {
        throw InputError("-time '" + text_ + "' selects no time folder; available: " +
                         listTimeNames(sorted));
    }
    return result;
}

}  // namespace dem::caseio
