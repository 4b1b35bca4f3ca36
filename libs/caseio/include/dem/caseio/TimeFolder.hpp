#pragma once
/// \file TimeFolder.hpp
/// One time folder of a case ("0.01/"): its time, its name as written, and where it is.

#include <filesystem>
#include <string>

namespace dem::caseio {

struct TimeFolder {
    double value = 0.0;             ///< the time, s
    std::string name;               ///< the folder name as on disk ("0.01", "1e-05")
    std::filesystem::path path;     ///< the folder (case root / name)
};

}  // namespace dem::caseio
