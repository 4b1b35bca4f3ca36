#pragma once
/// \file TemporaryName.hpp
/// The names of the hidden temporaries that atomic writes leave beside their targets:
/// ".<name>.tmp.<pid>" for what is being written, ".<name>.tmp.old.<pid>" for an old folder
/// moved aside during a replacement. Internal to dem_caseio.

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace dem::caseio::detail {

/// ".<name>.tmp.<pid>" beside `target`, for this process.
std::filesystem::path stagingSibling(std::filesystem::path const& target);

/// ".<name>.tmp.old.<pid>" beside `target`, for this process.
std::filesystem::path asideSibling(std::filesystem::path const& target);

/// What a temporary's name says about it.
struct TemporaryName {
    std::string target;  ///< the name of the file or folder it was meant to become or was
    bool isAside = false;  ///< an old folder moved aside, not a new one being written
    long pid = 0;        ///< the process that made it
};

/// The parts of `name` if it is one of the two temporary forms, else nullopt.
std::optional<TemporaryName> parseTemporaryName(std::string_view name);

}  // namespace dem::caseio::detail
