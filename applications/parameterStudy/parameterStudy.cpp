// parameterStudy: one flow case per variant and angle from one prepared sample, run a few at a time,
// resumed after an interruption, analysed and summarised (system/parameterStudyDict). See
// ParameterStudy.hpp.
//
//   parameterStudy [-case STUDY] [-jobs N] [-report] [-quiet]

#include "dem/caseio/Arguments.hpp"
#include "dem/caseio/GuardedMain.hpp"
#include "dem/caseio/InputError.hpp"
#include "dem/tools/ParameterStudy.hpp"

#include <iostream>

int main(int argc, char* argv[]) {
    return dem::caseio::guardedMain("parameterStudy", [&] {
        namespace po = boost::program_options;
        dem::caseio::CommandLine commandLine(
            {"parameterStudy",
             "Makes one flow case per variant (keyword edits of the sample's dictionaries) and angle from one prepared sample, "
             "runs them a few at a time with one progress line, resumes after an interruption, and tabulates and plots "
             "v_s, the solid-like fraction by each criterion, KE*, contacts and bridges per variant and angle "
             "(system/parameterStudyDict -> <variant>/alpha<angle>/, summary.dat, summary.txt, PNGs).",
             false});
        commandLine.options().add_options()
            ("jobs", po::value<int>()->value_name("N"), "runs at a time, one thread each (default: the dictionary's 'jobs')")
            ("report", "tabulate and plot the runs that reached endTime (analysing those not analysed yet); make no case, start no run")
            ("quiet", "no progress lines");
        if (!commandLine.parse(argc, argv, std::cout)) return 0;
        dem::tools::StudyOptions options;
        options.reportOnly = commandLine.has("report");
        options.quiet = commandLine.has("quiet");
        if (commandLine.has("jobs")) {
            options.jobs = commandLine.values()["jobs"].as<int>();
            if (options.jobs < 1 || options.jobs > 256) {
                throw dem::caseio::InputError("-jobs takes a whole number in [1, 256]; see 'parameterStudy -help'");
            }
        }
        dem::caseio::CaseDirectory const study(commandLine.caseDir());
        return dem::tools::runParameterStudy(study, options, std::cout, std::cerr);
    });
}
