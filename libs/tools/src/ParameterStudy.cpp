// parameterStudy's work (ParameterStudy.hpp): cases made from one sample by keyword edits, run as
// child processes a few at a time, resumed, analysed and summarised.

#include "dem/tools/ParameterStudy.hpp"

#include "dem/app/FlowRun.hpp"
#include "dem/caseio/AtomicFile.hpp"
#include "dem/caseio/DictionaryText.hpp"
#include "dem/caseio/InputError.hpp"
#include "dem/caseio/NumberFormat.hpp"
#include "dem/caseio/Table.hpp"
#include "dem/post/Gnuplot.hpp"
#include "dem/post/PlainTable.hpp"
#include "dem/post/ProfileAverage.hpp"
#include "dem/post/TimeSeries.hpp"
#include "dem/tools/CaseFileCheck.hpp"

#include <spawn.h>
#include <sys/wait.h>
#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <ostream>
#include <regex>
#include <set>
#include <sstream>
#include <thread>

extern char** environ;

namespace dem::tools {

namespace fs = std::filesystem;
using caseio::CaseDirectory;
using caseio::Dictionary;
using caseio::DictionaryText;
using caseio::InputError;

namespace {

constexpr char const* application = "parameterStudy";
constexpr char const* settingsFile = "system/parameterStudyDict";

/// The files a variant may edit: a flow case's own, and the sample's preparation.
std::set<std::string> const& flowCaseFiles()
{
    static std::set<std::string> const files = {"constant/granularProperties", "constant/capillaryProperties",
                                                "system/controlDict",          "system/layerProfileDict",
                                                "system/steadyStateDict",      "system/forcePdfDict"};
    return files;
}
bool isSampleFile(std::string const& file) { return file == "system/baseGlueDict" || file == "system/packGeneratorDict"; }

/// The keywords of controlDict that the study sets itself.
std::set<std::string> const& studyControlKeys()
{
    static std::set<std::string> const keys = {"endTime", "startFrom", "startTime", "writeInterval", "threads"};
    return keys;
}

std::string numberText(double v) { return caseio::formatNumber(v, "%.10g"); }

std::string duration(double seconds)
{
    if (!std::isfinite(seconds) || seconds < 0) return "?";
    long const s = std::lround(seconds);
    std::ostringstream out;
    if (s >= 3600) out << s / 3600 << " h " << (s % 3600) / 60 << " min";
    else if (s >= 60) out << s / 60 << " min " << s % 60 << " s";
    else out << s << " s";
    return out.str();
}

/// The time of the last whole row of a case's energy.dat (0 when there is none).
double lastEnergyTime(fs::path const& caseDir)
{
    std::ifstream in(caseDir / "postProcessing" / "energy" / "energy.dat");
    double last = 0.0;
    for (std::string line; std::getline(in, line);) {
        if (line.empty() || line[0] == '#' || in.eof()) continue;
        std::istringstream words(line);
        double t = 0.0;
        if (words >> t) last = t;
    }
    return last;
}

/// The latest time folder of a case (0 when it has none).
double latestTime(fs::path const& caseDir)
{
    auto const latest = CaseDirectory(caseDir).latestTime();
    return latest ? latest->value : 0.0;
}

/// True when a case's latest time is its endTime: within one time step of it, since the run
/// stops at the last whole step before endTime when endTime is not a multiple of deltaT.
bool reached(fs::path const& caseDir, double t, double endTime)
{
    double const deltaT = Dictionary::read(caseDir / "system" / "controlDict", "system/controlDict").scalarOr("deltaT", 0.0);
    return t >= endTime * (1.0 - 1e-9) - deltaT;
}

void copyFolder(fs::path const& from, fs::path const& to)
{
    fs::create_directories(to);
    fs::copy(from, to, fs::copy_options::recursive | fs::copy_options::overwrite_existing);
}

/// A child process: `executable args...` with stdout and stderr appended to `logFile`, one thread.
pid_t spawn(fs::path const& executable, std::vector<std::string> const& args, fs::path const& logFile)
{
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, logFile.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    posix_spawn_file_actions_adddup2(&actions, 1, 2);
    std::vector<std::string> words{executable.string()};
    words.insert(words.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (std::string& w : words) argv.push_back(w.data());
    argv.push_back(nullptr);
    std::vector<std::string> environment{"OMP_NUM_THREADS=1"};
    for (char** e = environ; *e != nullptr; ++e) {
        if (std::string_view(*e).starts_with("OMP_NUM_THREADS=")) continue;
        environment.emplace_back(*e);
    }
    std::vector<char*> envp;
    for (std::string& e : environment) envp.push_back(e.data());
    envp.push_back(nullptr);
    pid_t pid = 0;
    int const rc = posix_spawn(&pid, executable.c_str(), &actions, nullptr, argv.data(), envp.data());
    posix_spawn_file_actions_destroy(&actions);
    if (rc != 0) throw std::system_error(rc, std::generic_category(), "cannot start " + executable.string());
    return pid;
}

/// Runs a child to its end; its exit status (128 + signal when killed).
int runToEnd(fs::path const& executable, std::vector<std::string> const& args, fs::path const& logFile)
{
    pid_t const pid = spawn(executable, args, logFile);
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

/// The folder of the running executable (bin/): the applications a study runs sit beside it.
fs::path binFolder() { return fs::read_symlink("/proc/self/exe").parent_path(); }

fs::path requireApplication(std::string const& name)
{
    fs::path const exe = binFolder() / name;
    if (!fs::exists(exe)) throw InputError("no " + exe.string() + " beside parameterStudy (run ./Allwmake)");
    return exe;
}

/// One case file of `from` with `edits` applied and checked (InputError naming the variant).
std::string editedFile(fs::path const& checkCase, fs::path const& from, std::string const& file,
                       std::vector<std::pair<std::string, std::string>> const& edits, std::string const& variant,
                       std::ostream& log)
{
    try {
        if (!fs::exists(from / file)) throw InputError(file + ": missing in " + from.string());
        DictionaryText text = DictionaryText::read(from / file, file);
        std::vector<std::string> keys;
        for (auto const& [key, value] : edits) {
            text.set(key, value);
            keys.push_back(key);
        }
        checkEditedCaseFile(checkCase, file, text.text(), keys, application, log);
        return text.text();
    } catch (InputError const& e) {
        throw InputError("variant '" + variant + "' of " + settingsFile + ": " + e.what());
    }
}

/// One run: a variant at an angle.
struct Run {
    std::size_t variant = 0, angle = 0;
    std::string name;  ///< "kappaDoubled/alpha23"
    fs::path path;
    enum class State { queued, running, done, failed } state = State::queued;
    pid_t pid = 0;
    double startedAt = 0.0;  ///< flow time when this session started it
    std::string why;         ///< of a failure
};

/// The study's own keywords of a case's controlDict: from its latest time to the study's endTime,
/// one thread. Written only when they change (a study carried on to a later endTime).
void setStudyControl(fs::path const& caseDir, StudySettings const& s)
{
    fs::path const file = caseDir / "system" / "controlDict";
    DictionaryText control = DictionaryText::read(file, "system/controlDict");
    std::string const before = control.text();
    control.set("startFrom", "latestTime");
    control.set("endTime", numberText(s.endTime));
    if (s.writeInterval) control.set("writeInterval", numberText(*s.writeInterval));
    control.set("threads", "1");
    if (control.text() != before) caseio::writeFileAtomically(file, control.text());
}

std::string readWhole(fs::path const& file)
{
    std::ifstream in(file);
    std::stringstream text;
    text << in.rdbuf();
    return in ? text.str() : std::string();
}

/// The edits of `v` to the files that `keep` accepts, as one line:
/// "constant/capillaryProperties: cohesionStress 235.04; system/baseGlueDict: ...".
template <class Keep>
std::string editsText(StudyVariant const& v, Keep keep)
{
    std::string out;
    for (auto const& [file, keys] : v.edits) {
        if (!keep(file)) continue;
        out += (out.empty() ? "" : "; ") + file + ":";
        for (auto const& [key, value] : keys) out += " " + key + " " + value;
    }
    return out;
}

/// The record of how a variant's own sample was prepared.
std::string sampleRecord(StudySettings const& s, StudyVariant const& v)
{
    Dictionary d("system/parameterStudySample");
    d.set("variant", v.name);
    d.set("sample", s.sampleAsGiven);
    d.set("edits", editsText(v, isSampleFile));
    return d.toString("parameterStudySample", "system");
}

/// The record of how a case was made, compared on a resume.
std::string caseRecord(StudySettings const& s, StudyVariant const& v, std::size_t angle)
{
    Dictionary d("system/parameterStudyRun");
    d.set("variant", v.name);
    d.set("inclination", s.angles[angle]);
    d.set("sample", s.sampleAsGiven);
    d.set("edits", v.describe());
    return d.toString("parameterStudyRun", "system");
}

/// The averages of one finished run over its steady window (or its second half).
struct RunSummary {
    double vs = NAN, vsErr = NAN, vsGDropped = NAN;
    std::vector<double> fractions;  ///< in the order of post::everyCriterionFractionNames()
    double ke = NAN, contacts = NAN, bridges = NAN;
    bool steady = false, arrested = false;
    double averageFrom = NAN, endTime = NAN;
    int frames = 0;
};

std::vector<double> columnFrom(post::PlainTable const& t, std::string const& name, double from)
{
    std::size_t const time = t.column("time"), c = t.column(name);
    std::vector<double> out;
    for (auto const& row : t.rows) {
        if (row[time] >= from - 1e-12) out.push_back(row[c]);
    }
    return out;
}

/// layerProfile -timeSeries and steadyState on a finished case (when not done yet), then its summary.
RunSummary analyse(Run const& run, std::ostream& log)
{
    fs::path const series = run.path / "postProcessing" / "layerProfile" / "timeSeries" / "boundary.dat";
    fs::path const report = run.path / "postProcessing" / "steadyState" / "report";
    bool const stale = !fs::exists(series) || !fs::exists(report) ||
                       fs::last_write_time(series) < fs::last_write_time(run.path / "postProcessing" / "energy" / "energy.dat");
    if (stale) {
        if (runToEnd(requireApplication("layerProfile"), {"-case", run.path.string(), "-timeSeries"},
                     run.path / "log.layerProfile.timeSeries") != 0) {
            throw InputError(run.name + ": layerProfile -timeSeries failed; see " + (run.path / "log.layerProfile.timeSeries").string());
        }
        if (runToEnd(requireApplication("steadyState"), {"-case", run.path.string()}, run.path / "log.steadyState") != 0) {
            throw InputError(run.name + ": steadyState failed; see " + (run.path / "log.steadyState").string());
        }
        log << application << ": analysed " << run.name << "\n";
    }
    RunSummary r;
    Dictionary const rep = Dictionary::read(report, (run.name + "/postProcessing/steadyState/report"));
    r.steady = rep.booleanOr("steady", false);
    r.arrested = rep.booleanOr("arrested", false);
    r.averageFrom = rep.scalar("averageFrom");
    post::PlainTable const b = post::readPlainTable(series, run.name + "/postProcessing/layerProfile/timeSeries/boundary.dat");
    post::PlainTable const e = post::readPlainTable(run.path / "postProcessing" / "energy" / "energy.dat",
                                                    run.name + "/postProcessing/energy/energy.dat");
    std::vector<double> const vs = columnFrom(b, "surfaceVelocityNorm", r.averageFrom);
    r.frames = static_cast<int>(vs.size());
    post::MeanAndError const surface = post::meanAndError(vs);
    r.vs = surface.mean;
    r.vsErr = surface.error;
    double const g = Dictionary::read(run.path / "constant" / "gravity", "constant/gravity").scalar("g");
    r.vsGDropped = r.vs * std::sqrt(g);
    r.fractions.clear();
    for (std::string const& name : post::everyCriterionFractionNames()) {
        r.fractions.push_back(post::meanAndError(columnFrom(b, name, r.averageFrom)).mean);
    }
    r.ke = post::meanAndError(columnFrom(e, "normalizedKE", r.averageFrom)).mean;
    r.contacts = post::meanAndError(columnFrom(e, "contacts", r.averageFrom)).mean;
    r.bridges = post::meanAndError(columnFrom(e, "bridges", r.averageFrom)).mean;
    r.endTime = e.rows.empty() ? NAN : e.rows.back()[e.column("time")];
    return r;
}

/// The 1-based number of column `name` (for gnuplot's $N).
int columnNumber(std::vector<std::string> const& columns, std::string const& name)
{
    return static_cast<int>(std::find(columns.begin(), columns.end(), name) - columns.begin()) + 1;
}

std::vector<std::string> summaryColumns()
{
    return {"variant", "angle", "vs", "vsErr", "vsGDropped", "solidFractionNeighbourRatio", "solidFractionPlugVelocity",
            "solidFractionShearRate", "KE", "contacts", "bridges", "steady", "arrested", "averageFrom", "endTime", "frames"};
}

std::string gnuplotQuoted(std::string const& s)
{
    std::string out = "\"";
    for (char c : s) out += (c == '"' || c == '\\') ? std::string("\\") + c : std::string(1, c);
    return out + "\"";
}

/// plots.gp: time series per angle (one panel each, a line per variant; `runs` have been analysed)
/// and the summary against the angle (a line per variant of `summarised`, those with a row).
std::string plotScript(StudySettings const& s, std::vector<Run> const& runs, std::vector<std::size_t> const& summarised,
                       fs::path const& study)
{
    std::ostringstream gp;
    gp << "# Drawn by parameterStudy; redraw with: cd " << study.string() << " && gnuplot plots.gp\n"
       << "set terminal pngcairo size 1400, 420 font \",10\" noenhanced\nset grid\n";
    auto const panels = [&](std::string const& png, std::string const& file, int column,
                            std::string const& ylabel, bool logscale) {
        gp << "set output \"" << png << "\"\nset multiplot layout 1," << s.angles.size() << " title "
           << gnuplotQuoted(ylabel + " against time, per variant") << "\n";
        gp << (logscale ? "set logscale y\n" : "unset logscale y\n");
        for (std::size_t a = 0; a < s.angles.size(); ++a) {
            gp << "set title " << gnuplotQuoted(numberText(s.angles[a]) + " degrees") << "\nset xlabel \"t [s]\"\nset ylabel "
               << gnuplotQuoted(ylabel) << "\nset key bottom right font \",8\"\n";
            if (std::none_of(runs.begin(), runs.end(), [&](Run const& r) { return r.angle == a; })) {
                gp << "set label 2 \"no run analysed yet\" at graph 0.5, graph 0.5 center\nunset logscale y\n"
                   << "plot [0:1] [0:1] NaN notitle\nunset label 2\n" << (logscale ? "set logscale y\n" : "");
                continue;
            }
            gp << "plot ";
            bool first = true;
            for (Run const& r : runs) {
                if (r.angle != a) continue;
                gp << (first ? "" : ", ") << gnuplotQuoted(fs::relative(r.path / file, study).string()) << " using 1:(";
                if (logscale) gp << "$" << column << " > 0 ? ";
                gp << "$" << column << (logscale ? " : 1/0" : "") << ") with lines linewidth 1.5 linecolor " << r.variant + 1
                   << " title " << gnuplotQuoted(s.variants[r.variant].name);
                first = false;
            }
            gp << "\n";
        }
        gp << "unset multiplot\n";
    };
    std::string const series = "postProcessing/layerProfile/timeSeries/boundary.dat";
    std::string const energy = "postProcessing/energy/energy.dat";
    std::vector<std::string> const boundaryColumns = post::boundarySeriesColumns();
    std::vector<std::string> const energyColumns = app::energyColumns();
    panels("keVsTime.png", energy, columnNumber(energyColumns, "normalizedKE"), "KE* = <E_kin> / (<m> g <d> / 2)", true);
    panels("surfaceVelocityVsTime.png", series, columnNumber(boundaryColumns, "surfaceVelocityNorm"), "v_s / sqrt(g <d>)", false);
    panels("solidFractionShearRateVsTime.png", series, columnNumber(boundaryColumns, "solidFractionShearRate"),
           "solid-like fraction (shearRate)", false);
    panels("solidFractionPlugVelocityVsTime.png", series, columnNumber(boundaryColumns, "solidFractionPlugVelocity"),
           "solid-like fraction (plugVelocity)", false);
    panels("solidFractionNeighbourRatioVsTime.png", series, columnNumber(boundaryColumns, "solidFractionNeighbourRatio"),
           "solid-like fraction (neighbourRatio)", false);
    panels("contactsVsTime.png", energy, columnNumber(energyColumns, "contacts"), "contacts", false);
    panels("bridgesVsTime.png", energy, columnNumber(energyColumns, "bridges"), "liquid bridges", false);
    // The summary against the angle: a line per variant (summary.dat, column variant = index).
    gp << "set output \"summary.png\"\nset terminal pngcairo size 1400, 840 font \",10\" noenhanced\n"
       << "unset logscale y\nset key top left font \",8\"\nset multiplot layout 2,3 title \"averages over each run's steady window (or its second half)\"\n"
       << "set xlabel \"inclination [degrees]\"\n";
    struct Panel { char const* column; char const* label; };
    for (Panel const p : {Panel{"vs", "v_s / sqrt(g <d>)"}, Panel{"vsGDropped", "v_s / sqrt(<d>), <d> in m (hypothesis)"},
                          Panel{"KE", "KE*"}, Panel{"solidFractionShearRate", "solid-like fraction (shearRate)"},
                          Panel{"solidFractionPlugVelocity", "solid-like fraction (plugVelocity)"},
                          Panel{"solidFractionNeighbourRatio", "solid-like fraction (neighbourRatio)"}}) {
        gp << "set title " << gnuplotQuoted(p.label) << "\nset ylabel " << gnuplotQuoted(p.label) << "\nplot ";
        bool first = true;
        for (std::size_t v = 0; v < s.variants.size(); ++v) {
            if (std::find(summarised.begin(), summarised.end(), v) == summarised.end()) continue;  // no row: gnuplot would stop
            gp << (first ? "" : ", ") << "\"summary.dat\" using ($1 == " << v << " ? $2 : 1/0):" << columnNumber(summaryColumns(), p.column)
               << " with linespoints linewidth 1.5 linecolor " << v + 1 << " title " << gnuplotQuoted(s.variants[v].name);
            first = false;
        }
        if (first) gp << "[0:1] [0:1] NaN notitle";
        gp << "\n";
    }
    gp << "unset multiplot\n";
    return gp.str();
}

}  // namespace

bool StudyVariant::regluesBase() const
{
    return std::any_of(edits.begin(), edits.end(), [](auto const& e) { return isSampleFile(e.first); });
}

bool StudyVariant::repacks() const
{
    return std::any_of(edits.begin(), edits.end(), [](auto const& e) { return e.first == "system/packGeneratorDict"; });
}

std::string StudyVariant::describe() const
{
    std::string const out = editsText(*this, [](std::string const&) { return true; });
    return out.empty() ? "(the sample's settings)" : out;
}

StudySettings readStudySettings(CaseDirectory const& study, std::ostream& log)
{
    Dictionary const d = study.systemDict("parameterStudyDict");
    StudySettings s;
    s.sampleAsGiven = d.word("sample");
    fs::path sample = s.sampleAsGiven;
    if (sample.is_relative()) sample = study.root() / sample;
    s.sample = fs::weakly_canonical(sample);
    for (char const* f : {"0/particles.vtp", "constant/granularProperties", "constant/capillaryProperties", "constant/domain",
                          "system/controlDict"}) {
        if (!fs::exists(s.sample / f)) {
            throw d.errorAt("sample", "the sample '" + d.word("sample") + "' has no " + f +
                                          " (a settled sample: run packGenerator and baseGlue there)");
        }
    }
    s.angles = d.scalarList("angles");
    if (s.angles.empty()) throw d.errorAt("angles", "'angles' needs one inclination or more, in degrees: (23 25 27)");
    for (double const a : s.angles) {
        if (!(a >= 0 && a < 90)) throw d.errorAt("angles", "every angle must be in [0, 90) degrees; found " + numberText(a));
        std::string const name = "alpha" + numberText(a);
        if (std::find(s.angleNames.begin(), s.angleNames.end(), name) != s.angleNames.end()) {
            throw d.errorAt("angles", "the angle " + numberText(a) + " is given twice");
        }
        s.angleNames.push_back(name);
    }
    s.endTime = d.scalar("endTime", Dictionary::Range::positive());
    if (d.found("writeInterval")) s.writeInterval = d.scalar("writeInterval", Dictionary::Range::positive());
    s.jobs = static_cast<int>(d.integerOr("jobs", 1, Dictionary::Range::closed(1, 256)));
    s.progressInterval = d.scalarOr("progressInterval", 30.0, Dictionary::Range::nonNegative());
    if (!d.isSubDict("variants")) throw d.errorAt("variants", "'variants' must be a sub-dictionary: variants { name { file { key value; } } }");
    Dictionary const& variants = d.subDict("variants");
    static std::regex const validName("[A-Za-z0-9_.+-]+");
    for (std::string const& name : variants.keys()) {
        if (!std::regex_match(name, validName)) {
            throw variants.errorAt(name, "variant name '" + name + "': letters, digits and '_.+-' only (it names a folder)");
        }
        if (!variants.isSubDict(name)) {
            throw variants.errorAt(name, "variant '" + name + "' must be a sub-dictionary of file edits: " + name +
                                             " { constant/capillaryProperties { cohesionStress 235.04; } }");
        }
        StudyVariant v;
        v.name = name;
        Dictionary const& files = variants.subDict(name);
        for (std::string const& file : files.keys()) {
            if (!files.isSubDict(file)) {
                throw files.errorAt(file, "in variant '" + name + "', '" + file + "' must be a file of the case with its edits: " +
                                              file + " { keyword value; }");
            }
            if (flowCaseFiles().count(file) == 0 && !isSampleFile(file)) {
                std::string valid;
                for (std::string const& f : flowCaseFiles()) valid += f + ", ";
                throw files.errorAt(file, "variant '" + name + "' edits '" + file + "', which a study does not vary; valid: " + valid +
                                              "system/baseGlueDict, system/packGeneratorDict (constant/gravity and constant/domain "
                                              "come from the angles and the sample)");
            }
            Dictionary const& keys = files.subDict(file);
            std::vector<std::pair<std::string, std::string>> edits;
            for (std::string const& key : keys.keys()) {
                if (keys.isSubDict(key)) throw keys.errorAt(key, "an edit is 'keyword value;' (KEY/SUB for a sub-dictionary's entry)");
                if (file == "system/controlDict" && studyControlKeys().count(key) != 0) {
                    throw keys.errorAt(key, "'" + key + "' of system/controlDict is the study's own (endTime, writeInterval in " +
                                                std::string(settingsFile) + ")");
                }
                edits.emplace_back(key, keys.valueText(key));
            }
            v.edits.emplace_back(file, std::move(edits));
        }
        s.variants.push_back(std::move(v));
    }
    if (s.variants.empty()) throw d.errorAt("variants", "no variant: give one at least (defaults { } runs the sample as it is)");
    d.warnUnknown(log);
    // Every edit checked before anything is made.
    for (StudyVariant const& v : s.variants) {
        for (auto const& [file, edits] : v.edits) (void)editedFile(s.sample, s.sample, file, edits, v.name, log);
    }
    return s;
}

int runParameterStudy(CaseDirectory const& study, StudyOptions const& options, std::ostream& log, std::ostream& err)
{
    StudySettings const s = readStudySettings(study, log);
    int const jobs = options.jobs > 0 ? options.jobs : s.jobs;
    fs::path const root = fs::weakly_canonical(fs::absolute(study.root()));
    std::vector<Run> runs;
    for (std::size_t v = 0; v < s.variants.size(); ++v) {
        for (std::size_t a = 0; a < s.angles.size(); ++a) {
            Run r;
            r.variant = v;
            r.angle = a;
            r.name = s.variants[v].name + "/" + s.angleNames[a];
            r.path = root / s.variants[v].name / s.angleNames[a];
            runs.push_back(r);
        }
    }
    // What is there already: a case made with other settings is not touched.
    for (Run& r : runs) {
        if (!fs::exists(r.path)) continue;
        fs::path const record = r.path / "system" / "parameterStudyRun";
        if (readWhole(record) != caseRecord(s, s.variants[r.variant], r.angle)) {
            throw InputError(r.name + " was made with other settings than " + settingsFile + " gives now (see " + record.string() +
                             "): remove it to make it again, or give the variant another name");
        }
        if (!options.reportOnly) setStudyControl(r.path, s);
        if (reached(r.path, latestTime(r.path), s.endTime)) r.state = Run::State::done;
    }
    if (!options.reportOnly) {
        study.removeStaleTemporaries();
        fs::path const wetFlowSolver = requireApplication("wetFlowSolver");
        // The samples of the variants that glue the base again, then the missing cases.
        std::map<std::size_t, fs::path> samples;
        for (std::size_t v = 0; v < s.variants.size(); ++v) {
            StudyVariant const& variant = s.variants[v];
            if (!variant.regluesBase()) {
                samples[v] = s.sample;
                continue;
            }
            fs::path const target = root / variant.name / "sample";
            samples[v] = target;
            std::string const record = sampleRecord(s, variant);
            if (fs::exists(target)) {
                if (readWhole(target / "system" / "parameterStudySample") != record) {
                    throw InputError(variant.name + "/sample was prepared with other settings than " + settingsFile +
                                     " gives now (see " + (target / "system" / "parameterStudySample").string() +
                                     "): remove " + variant.name + "/ to make it again, or give the variant another name");
                }
                continue;
            }
            caseio::AtomicDirectory prepared(target);
            fs::path const& staging = prepared.staging();
            copyFolder(s.sample / "system", staging / "system");
            copyFolder(s.sample / "constant", staging / "constant");
            fs::remove(staging / "constant" / "domain");
            for (auto const& [file, edits] : variant.edits) {
                if (!isSampleFile(file)) continue;
                caseio::writeFileAtomically(staging / file, editedFile(s.sample, s.sample, file, edits, variant.name, log));
            }
            std::vector<std::string> steps;
            if (variant.repacks()) steps.push_back("packGenerator");
            steps.push_back("baseGlue");
            for (std::string const& step : steps) {
                log << application << ": " << variant.name << ": " << step << " (" << variant.describe() << ")" << std::endl;
                int const rc = runToEnd(requireApplication(step), {"-case", staging.string(), "-quiet", "-overwrite"},
                                        staging / ("log." + step));
                if (rc != 0) {
                    fs::path const kept = root / variant.name / ("sample.failed." + step);
                    fs::remove_all(kept);
                    fs::rename(staging, kept);
                    err << application << ": " << variant.name << ": " << step << " failed (exit " << rc << "); see "
                        << (kept / ("log." + step)).string() << "\n";
                    return 1;
                }
            }
            caseio::writeFileAtomically(staging / "system" / "parameterStudySample", record);
            prepared.commit();
        }
        for (Run& r : runs) {
            if (fs::exists(r.path)) continue;
            StudyVariant const& variant = s.variants[r.variant];
            fs::path const from = samples[r.variant];
            caseio::AtomicDirectory made(r.path);
            fs::path const& staging = made.staging();
            copyFolder(from / "0", staging / "0");
            copyFolder(from / "system", staging / "system");
            fs::remove(staging / "system" / "parameterStudySample");
            fs::create_directories(staging / "constant");
            for (char const* f : {"granularProperties", "capillaryProperties"}) {
                fs::copy_file(s.sample / "constant" / f, staging / "constant" / f);
            }
            fs::copy_file(from / "constant" / "domain", staging / "constant" / "domain");
            for (auto const& [file, edits] : variant.edits) {
                if (isSampleFile(file)) continue;
                caseio::writeFileAtomically(staging / file, editedFile(s.sample, staging, file, edits, variant.name, log));
            }
            // The angle, keeping the sample's g.
            DictionaryText gravity = fs::exists(s.sample / "constant" / "gravity")
                                         ? DictionaryText::read(s.sample / "constant" / "gravity", "constant/gravity")
                                         : DictionaryText("g 9.81;\n", "constant/gravity");
            gravity.set("inclination", numberText(s.angles[r.angle]));
            caseio::writeFileAtomically(staging / "constant" / "gravity", gravity.text());
            setStudyControl(staging, s);
            caseio::writeFileAtomically(staging / "system" / "parameterStudyRun", caseRecord(s, variant, r.angle));
            made.commit();
        }

        // The runs, `jobs` at a time, with one progress line across all of them.
        std::size_t const total = runs.size();
        auto const countIn = [&](Run::State state) {
            return static_cast<std::size_t>(std::count_if(runs.begin(), runs.end(), [&](Run const& r) { return r.state == state; }));
        };
        for (Run& r : runs) r.startedAt = latestTime(r.path);
        log << application << ": " << total << " runs (" << s.variants.size() << " variants x " << s.angles.size()
            << " angles) of " << s.endTime << " s in " << root.string() << ": " << countIn(Run::State::done) << " done, "
            << countIn(Run::State::queued) << " to run, " << jobs << " at a time" << std::endl;
        auto const wallStart = std::chrono::steady_clock::now();
        auto lastProgress = wallStart;
        auto const elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count(); };
        while (countIn(Run::State::queued) + countIn(Run::State::running) > 0) {
            for (Run& r : runs) {
                if (countIn(Run::State::running) >= static_cast<std::size_t>(jobs)) break;
                if (r.state != Run::State::queued) continue;
                std::ofstream(r.path / "log.wetFlowSolver", std::ios::app)
                    << "parameterStudy: wetFlowSolver from t = " << r.startedAt << " s\n";
                r.pid = spawn(wetFlowSolver, {"-case", r.path.string()}, r.path / "log.wetFlowSolver");
                r.state = Run::State::running;
                log << application << ": started " << r.name << " from t = " << r.startedAt << " s" << std::endl;
            }
            int status = 0;
            pid_t const finished = ::waitpid(-1, &status, WNOHANG);
            if (finished > 0) {
                for (Run& r : runs) {
                    if (r.state != Run::State::running || r.pid != finished) continue;
                    double const t = latestTime(r.path);
                    int const rc = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
                    if (rc == 0 && reached(r.path, t, s.endTime)) {
                        r.state = Run::State::done;
                        log << application << ": " << r.name << " reached " << t << " s" << std::endl;
                    } else {
                        r.state = Run::State::failed;
                        r.why = "exit " + std::to_string(rc) + " at t = " + numberText(t) + " s";
                        err << application << ": " << r.name << " failed (" << r.why << "); see " << (r.path / "log.wetFlowSolver").string()
                            << std::endl;
                    }
                }
                continue;
            }
            std::this_thread::sleep_for(std::chrono::milliseconds(500));
            if (!options.quiet && std::chrono::duration<double>(std::chrono::steady_clock::now() - lastProgress).count() >= s.progressInterval) {
                lastProgress = std::chrono::steady_clock::now();
                double advanced = 0.0, remaining = 0.0;
                std::ostringstream running;
                for (Run const& r : runs) {
                    double const t = r.state == Run::State::running ? lastEnergyTime(r.path) : latestTime(r.path);
                    if (r.state == Run::State::queued || r.state == Run::State::running) remaining += std::max(0.0, s.endTime - t);
                    if (r.state != Run::State::failed && r.startedAt < s.endTime) advanced += std::max(0.0, std::min(t, s.endTime) - r.startedAt);
                    if (r.state == Run::State::running) running << (running.tellp() > 0 ? ", " : "") << r.name << " " << numberText(t);
                }
                double const rate = advanced / elapsed();  // s of flow per wall second, all runs together
                log << application << ": " << countIn(Run::State::done) << "/" << total << " done, running " << running.str()
                    << " of " << s.endTime << " s; " << caseio::formatNumber(rate * 3600.0, "%.3g") << " s of flow per hour; about "
                    << duration(rate > 0 ? remaining / rate : NAN) << " left" << std::endl;
            }
        }
    }

    // The analysis of the finished runs and the summary.
    std::vector<std::vector<double>> rows;
    std::ostringstream text;
    text << "# parameterStudy: averages over each run's steady window (steadyState; its second half when not steady)\n"
         << "# v_s in sqrt(g <d>); v_s' = v_s sqrt(g): v / sqrt(<d>) with <d> in metres (the 'g dropped' reading, a hypothesis)\n";
    char line[512];
    std::snprintf(line, sizeof line, "%-18s %6s %8s %8s %8s %7s %7s %7s %9s %8s %8s %-9s %s\n", "# variant", "alpha", "v_s", "+-", "v_s'",
                  "phiNR", "phiPV", "phiSR", "KE*", "contacts", "bridges", "state", "edits");
    text << line;
    for (Run& r : runs) {
        if (r.state != Run::State::done) continue;
        RunSummary m;
        try {
            m = analyse(r, log);
        } catch (std::exception const& e) {
            r.state = Run::State::failed;
            r.why = std::string("its analysis failed: ") + e.what();
            err << application << ": " << r.name << ": " << r.why << std::endl;
            continue;
        }
        rows.push_back({static_cast<double>(r.variant), s.angles[r.angle], m.vs, m.vsErr, m.vsGDropped, m.fractions[0], m.fractions[1],
                        m.fractions[2], m.ke, m.contacts, m.bridges, m.steady ? 1.0 : 0.0, m.arrested ? 1.0 : 0.0, m.averageFrom,
                        m.endTime, static_cast<double>(m.frames)});
        std::string const state = m.arrested ? "arrested" : m.steady ? "steady" : "drifting";
        std::snprintf(line, sizeof line, "%-18s %6g %8.4g %8.2g %8.4g %7.3f %7.3f %7.3f %9.4g %8.0f %8.0f %-9s %s\n",
                      s.variants[r.variant].name.c_str(), s.angles[r.angle], m.vs, m.vsErr, m.vsGDropped, m.fractions[0], m.fractions[1],
                      m.fractions[2], m.ke, m.contacts, m.bridges, state.c_str(), s.variants[r.variant].describe().c_str());
        text << line;
    }
    std::size_t const failed = static_cast<std::size_t>(std::count_if(runs.begin(), runs.end(), [](Run const& r) { return r.state == Run::State::failed; }));
    std::size_t const missing = static_cast<std::size_t>(std::count_if(runs.begin(), runs.end(), [](Run const& r) { return r.state != Run::State::done; }));
    if (missing > 0) text << "# " << missing << " of " << runs.size() << " runs have not reached " << s.endTime << " s and are left out\n";
    caseio::writeTable(root / "summary.dat", summaryColumns(), rows);
    std::string names;
    for (std::size_t v = 0; v < s.variants.size(); ++v) names += std::to_string(v) + " " + s.variants[v].name + "\n";
    caseio::writeFileAtomically(root / "variants", names);
    caseio::writeFileAtomically(root / "summary.txt", text.str());
    log << text.str();
    std::vector<Run> analysed;
    for (Run const& r : runs) {
        if (fs::exists(r.path / "postProcessing" / "layerProfile" / "timeSeries" / "boundary.dat")) analysed.push_back(r);
    }
    std::vector<std::size_t> summarised;
    for (auto const& row : rows) summarised.push_back(static_cast<std::size_t>(row[0]));
    caseio::writeFileAtomically(root / "plots.gp", plotScript(s, analysed, summarised, root));
    if (auto const gnuplot = post::findGnuplot(); gnuplot && !analysed.empty()) {
        fs::remove(root / "log.gnuplot");
        int const rc = runToEnd(*gnuplot, {"-e", "cd " + gnuplotQuoted(root.string()), (root / "plots.gp").string()}, root / "log.gnuplot");
        log << application << ": " << (rc == 0 ? "plots in " + root.string() + " (plots.gp draws them again)" : "gnuplot failed; see log.gnuplot")
            << "\n";
    }
    log << application << ": -> " << (root / "summary.dat").string() << ", " << (root / "summary.txt").string() << "\n";
    if (failed > 0) {
        err << application << ": " << failed << " runs failed:";
        for (Run const& r : runs) {
            if (r.state == Run::State::failed) err << " " << r.name << " (" << r.why << ")";
        }
        err << "\n";
        return 1;
    }
    return 0;
}

}  // namespace dem::tools
