#pragma once
/// \file Gnuplot.hpp
/// The -plot option of layerProfile and forcePdf: PNGs drawn by gnuplot from the scripts in
/// etc/plot/ (`gnuplot -c etc/plot/<script> ARG1 ARG2 ...`). Without gnuplot the tables are still
/// written and -plot says why there is no picture.

#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

namespace dem::post {

/// The folder of the plotting scripts: $DEM_PROJECT_DIR/etc/plot when that variable is set (as
/// etc/RunFunctions and etc/bashrc set it), else etc/plot beside the bin/ of the running
/// executable. nullopt when neither holds a folder.
std::optional<std::filesystem::path> plotScriptDir();

/// The first `gnuplot` on PATH, or nullopt.
std::optional<std::filesystem::path> findGnuplot();

/// Runs `gnuplot -c <plotScriptDir()>/<script> args...`, its output going to this process's
/// stdout and stderr. Returns false, after one line on `log` saying why, when gnuplot or the
/// script is missing or gnuplot fails; `application` starts that line.
bool runPlotScript(std::string const& application, std::string const& script, std::vector<std::string> const& args,
                   std::ostream& log);

}  // namespace dem::post
