#pragma once
/// \file ParameterStudy.hpp
/// parameterStudy's work (docs/user/parameterStudy.md): from one prepared sample and
/// system/parameterStudyDict, one flow case per variant and angle, run a few at a time with one
/// progress line across all of them, resumed where an interruption left them, then analysed
/// (layerProfile -timeSeries, steadyState) and tabulated and plotted per variant and angle.
///
///     sample     "../sample";   // a settled sample (0/, constant/, system/), relative to the study
///     angles     (23 25 27);    // degrees
///     endTime    1.5;           // s of flow in each case
///     jobs       2;             // runs at a time, one thread each
///     variants
///     {
///         defaults     { }
///         kappaDoubled { constant/capillaryProperties { cohesionStress 235.04; } }
///         baseOfMeanGrains { system/baseGlueDict { baseDiameter 1.0667e-3; } }  // glued again
///     }
///
/// The study folder then holds <variant>/alpha<angle>/ (a case each), <variant>/sample/ where a
/// variant edits the sample's own preparation (system/baseGlueDict: baseGlue again on the sample's
/// packing; system/packGeneratorDict: packGenerator and baseGlue), and summary.dat, summary.txt and
/// the PNGs with plots.gp, their gnuplot script.

#include "dem/caseio/CaseDirectory.hpp"

#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace dem::tools {

/// One variant: keyword edits per case file.
struct StudyVariant {
    std::string name;
    /// (file, [(keyword, value), ...]) in the dictionary's order; file relative to a case.
    std::vector<std::pair<std::string, std::vector<std::pair<std::string, std::string>>>> edits;
    bool regluesBase() const;  ///< edits system/baseGlueDict or system/packGeneratorDict
    bool repacks() const;      ///< edits system/packGeneratorDict
    /// The edits as one line, "constant/capillaryProperties: cohesionStress 235.04", for tables
    /// and the record of each case; "(the sample's settings)" when there are none.
    std::string describe() const;
};

struct StudySettings {
    std::filesystem::path sample;       ///< absolute
    std::string sampleAsGiven;          ///< as the dictionary writes it (the cases' record)
    std::vector<double> angles;         ///< degrees
    std::vector<std::string> angleNames;  ///< "alpha23", "alpha22.5"
    double endTime = 0.0;
    std::optional<double> writeInterval;
    int jobs = 1;
    double progressInterval = 30.0;     ///< wall seconds between progress lines
    std::vector<StudyVariant> variants;
};

/// Reads and checks system/parameterStudyDict of `study` and every variant's edits against the
/// sample, with the readers of the applications that read those files: a wrong keyword or value
/// is an InputError before anything is made or run.
StudySettings readStudySettings(caseio::CaseDirectory const& study, std::ostream& log);

struct StudyOptions {
    bool reportOnly = false;  ///< tabulate and plot what has run; make and run nothing
    int jobs = 0;             ///< runs at a time; 0: the dictionary's
    bool quiet = false;       ///< no progress lines
};

/// Makes the cases that are missing, runs those that have not reached endTime (a case run
/// before continues from its latest time folder), analyses the finished ones and writes the
/// summary. Returns 0 when every run reached endTime, 1 when some failed (each named on `err`
/// with its log); InputError for bad input.
int runParameterStudy(caseio::CaseDirectory const& study, StudyOptions const& options, std::ostream& log,
                      std::ostream& err);

}  // namespace dem::tools
