// caseDict: one keyword of a case dictionary read, set, added or removed from a script, the rest
// of the file kept as written (the counterpart of OpenFOAM's foamDictionary). See CaseDict.hpp.
//
//   caseDict [-case DIR] FILE [-keywords] [-entry KEY [-value | -set VALUE | -add VALUE | -remove]]

#include "dem/caseio/Arguments.hpp"
#include "dem/caseio/GuardedMain.hpp"
#include "dem/caseio/InputError.hpp"
#include "dem/tools/CaseDict.hpp"

#include <iostream>

int main(int argc, char* argv[]) {
    return dem::caseio::guardedMain("caseDict", [&] {
        namespace po = boost::program_options;
        dem::caseio::CommandLine commandLine(
            {"caseDict",
             "Prints, sets, adds or removes one keyword of a case dictionary, keeping the file's comments and layout; "
             "an edit is checked by the application that reads the file (the same messages) and written atomically.",
             false, "FILE", "the dictionary, relative to the case folder (e.g. constant/capillaryProperties)"});
        commandLine.options().add_options()
            ("entry", po::value<std::string>()->value_name("KEY"), "the keyword; KEY/SUB inside a sub-dictionary")
            ("value", "print the entry's value alone")
            ("keywords", "list the keywords (of the file, or of the sub-dictionary -entry names)")
            ("set", po::value<std::string>()->value_name("VALUE"), "give the entry this value (added when missing)")
            ("add", po::value<std::string>()->value_name("VALUE"), "add the entry, which must not exist yet")
            ("remove", "remove the entry");
        if (!commandLine.parse(argc, argv, std::cout)) return 0;
        using Action = dem::tools::CaseDictRequest::Action;
        dem::tools::CaseDictRequest request;
        request.file = commandLine.positional();
        if (commandLine.has("entry")) request.entry = commandLine.values()["entry"].as<std::string>();
        int actions = 0;
        for (auto const& [name, action] : {std::pair{"value", Action::value}, {"keywords", Action::keywords},
                                           {"set", Action::set}, {"add", Action::add}, {"remove", Action::remove}}) {
            if (!commandLine.has(name)) continue;
            ++actions;
            request.action = action;
            if (action == Action::set || action == Action::add) {
                request.newValue = commandLine.values()[name].as<std::string>();
                // "-set -value": Boost takes the next option for the value; a value is never an option's name.
                for (char const* option : {"-entry", "-value", "-keywords", "-set", "-add", "-remove", "-case", "-help"}) {
                    if (request.newValue == option) {
                        throw dem::caseio::InputError(std::string("option '-") + name + "' needs a value, found the option '" +
                                                      option + "' after it; see 'caseDict -help'");
                    }
                }
            }
        }
        if (actions > 1) {
            throw dem::caseio::InputError("give one of -value, -keywords, -set, -add and -remove; see 'caseDict -help'");
        }
        return dem::tools::runCaseDict(commandLine.caseDir(), request, std::cout, std::cerr);
    });
}
