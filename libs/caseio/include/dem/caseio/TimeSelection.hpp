#pragma once
/// \file TimeSelection.hpp
/// Which time folders a post-processing application works on: OpenFOAM's `-time LIST` and
/// `-latestTime` (docs/user/case-format.md, "Command line").
///
/// LIST is comma-separated items, each a value `0.1` or an inclusive range `0.2:0.5`, `:0.3`
/// (up to 0.3), `0.5:` (from 0.5 on). A value must name an existing folder (to a relative 1e-9);
/// a range selects every folder inside it. With neither option, every time folder is selected.

#include "dem/caseio/TimeFolder.hpp"

#include <string>
#include <string_view>
#include <vector>

namespace dem::caseio {

class TimeSelection {
public:
    /// Selects every time folder.
    TimeSelection() = default;

    /// Selects every time folder.
    static TimeSelection all() { return {}; }

    /// Selects the latest time folder only (`-latestTime`).
    static TimeSelection latest();

    /// Parses a `-time` LIST ("0.1,0.2:0.5"); `latestTime` adds the latest folder as well.
    /// InputError for a malformed list, naming the bad item.
    static TimeSelection parse(std::string_view list, bool latestTime = false);

    /// Adds (or drops) the latest folder to the selection.
    TimeSelection& withLatestTime(bool latestTime = true);

    /// True if the latest folder is selected (`-latestTime`).
    bool selectsLatestTime() const { return latestTime_; }

    /// True if neither a list nor `-latestTime` was given: everything is selected.
    bool selectsAll() const { return items_.empty() && !latestTime_; }

    /// The `-time` LIST as given ("" if none).
    std::string const& text() const { return text_; }

    /// The selected folders of `available`, sorted by time, each once. InputError if a value
    /// names no folder ("no time folder 0.15; available: 0, 0.01, 0.02"), if the selection is
    /// empty ("-time '0.7:0.9' selects no time folder; available: ..."), or if there are no
    /// time folders at all.
    std::vector<TimeFolder> apply(std::vector<TimeFolder> const& available) const;

private:
    /// One item of the list: a value (from == to) or a range (open ends are infinite).
    struct Item {
        std::string text;
        bool isRange = false;
        double from = 0.0;
        double to = 0.0;
    };

    static Item parseItem(std::string_view item, std::string_view list);

    std::vector<Item> items_;
    std::string text_;
    bool latestTime_ = false;
};

/// The names of `folders` for messages: "0, 0.01, 0.02", shortened with "..." when there are
/// many.
std::string listTimeNames(std::vector<TimeFolder> const& folders);

}  // namespace dem::caseio
