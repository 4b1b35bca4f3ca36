#include "dem/caseio/Arguments.hpp"

#include "dem/caseio/InputError.hpp"

#include "EditDistance.hpp"

#include <algorithm>
#include <ostream>
#include <string_view>
#include <vector>

namespace dem::caseio {

namespace po = boost::program_options;

namespace {

/// Collects stray arguments (not options) so that the message can name them.
constexpr char const* strayArguments = "stray-arguments";

/// "--case" (how Boost names options) as the user writes it: "-case".
std::string asWritten(std::string name)
{
    if (name.starts_with("--")) {
        name.erase(0, 1);
    }
    return name;
}

/// Boost's message with every option as the user writes it: "'--perturb'" becomes "'-perturb'".
std::string optionsAsWritten(std::string message)
{
    for (std::size_t at = message.find("'--"); at != std::string::npos; at = message.find("'--", at + 2)) {
        message.erase(at + 1, 1);
    }
    return message;
}

std::vector<po::options_description const*> sections(po::options_description const& common,
                                                      po::options_description const& own)
{
    return {&common, &own};
}

}  // namespace

CommandLine::CommandLine(ApplicationInfo info)
    : info_(std::move(info)), common_("Options"), own_(info_.name + " options")
{
    common_.add_options()
        ("case", po::value<std::string>()->value_name("DIR"),
         "the case folder (default: the current folder)")
        ("help", po::bool_switch(), "print this help and exit");
    if (info_.timeSelection) {
        common_.add_options()
            ("time", po::value<std::string>()->value_name("LIST"),
             "the time folders to process: comma-separated values and inclusive ranges, "
             "e.g. 0.1,0.2:0.5 or 0.5: (default: all)")
            ("latestTime", po::bool_switch(), "process the latest time folder");
    }
}

bool CommandLine::parse(int argc, char const* const* argv, std::ostream& out)
{
    po::options_description all;
    all.add(common_).add(own_);
    all.add_options()(strayArguments, po::value<std::vector<std::string>>());
    po::positional_options_description positional;
    positional.add(strayArguments, -1);
    int const style = (po::command_line_style::unix_style |
                       po::command_line_style::allow_long_disguise) &
                      ~po::command_line_style::allow_guessing;
    std::string const seeHelp = "; see '" + info_.name + " -help'";

    values_.clear();
    try {
        po::store(po::command_line_parser(argc, argv).options(all).positional(positional)
                      .style(style).run(),
                  values_);
        if (values_["help"].as<bool>()) {
            printHelp(out);
            return false;
        }
        std::vector<std::string> stray;
        if (values_.count(strayArguments) != 0) stray = values_[strayArguments].as<std::vector<std::string>>();
        positional_.clear();
        if (!info_.positional.empty()) {
            if (stray.empty()) {
                throw InputError(info_.name + " needs " + info_.positional + ", " + info_.positionalMeaning + seeHelp);
            }
            positional_ = stray.front();
            stray.erase(stray.begin());
        }
        if (!stray.empty()) {
            throw InputError("unexpected argument '" + stray.front() + "': options start with '-'" +
                             (info_.positional.empty() ? "" : ", and " + info_.positional + " is given once") + seeHelp);
        }
        po::notify(values_);
    } catch (po::unknown_option const& e) {
        std::string const name = e.get_option_name();
        std::vector<std::string> known;
        for (po::options_description const* section : sections(common_, own_)) {
            for (auto const& option : section->options()) {
                known.push_back("-" + option->long_name());
            }
        }
        std::optional<std::string> const suggestion = detail::nearestMatch(name, known);
        throw InputError("unknown option '" + name + "'" +
                         (suggestion ? "; did you mean '" + *suggestion + "'?" : "") + seeHelp);
    } catch (po::invalid_command_line_syntax const& e) {
        std::string const name = asWritten(e.get_option_name());
        switch (e.kind()) {
        case po::invalid_command_line_syntax::missing_parameter:
            throw InputError("option '" + name + "' needs a value" + seeHelp);
        case po::invalid_command_line_syntax::extra_parameter:
            throw InputError("option '" + name + "' takes no value" + seeHelp);
        default:
            throw InputError("bad option '" + name + "'" + seeHelp);
        }
    } catch (po::multiple_occurrences const& e) {
        throw InputError("option '" + asWritten(e.get_option_name()) + "' is given twice" +
                         seeHelp);
    } catch (po::error_with_option_name const& e) {
        // "-perturb -case DIR": Boost takes "-case" for the value of -perturb.
        std::string const what = e.what();
        if (std::size_t const at = what.find("the argument ('-"); at != std::string::npos) {
            std::size_t const from = at + std::string_view("the argument ('").size();
            std::string const next = what.substr(from, what.find("')", from) - from);
            throw InputError("option '" + asWritten(e.get_option_name()) + "' needs a value, found the option '" + next +
                             "' after it" + seeHelp);
        }
        throw InputError("option '" + asWritten(e.get_option_name()) + "': " + optionsAsWritten(e.what()) + seeHelp);
    } catch (po::error const& e) {
        throw InputError(optionsAsWritten(e.what()) + seeHelp);
    }
    return true;
}

void CommandLine::printHelp(std::ostream& out) const
{
    std::vector<std::pair<std::string, std::string>> lines;
    std::size_t width = 0;
    for (po::options_description const* section : sections(common_, own_)) {
        for (auto const& option : section->options()) {
            std::string const parameter = option->format_parameter();
            std::string name = "-" + option->long_name();
            if (!parameter.empty()) {
                name += " " + parameter;
            }
            width = std::max(width, name.size());
            lines.emplace_back(std::move(name), option->description());
        }
    }
    out << "Usage: " << info_.name << " [OPTIONS]" << (info_.positional.empty() ? "" : " " + info_.positional) << "\n\n";
    if (!info_.purpose.empty()) {
        out << info_.purpose << "\n\n";
    }
    if (!info_.positional.empty()) {
        out << info_.positional << ": " << info_.positionalMeaning << "\n\n";
    }
    out << "Options:\n";
    for (auto const& [name, description] : lines) {
        out << "  " << name << std::string(width - name.size() + 3, ' ') << description << '\n';
    }
}

std::filesystem::path CommandLine::caseDir() const
{
    return has("case") ? std::filesystem::path(values_["case"].as<std::string>())
                       : std::filesystem::path(".");
}

TimeSelection CommandLine::timeSelection() const
{
    if (!info_.timeSelection) {
        return TimeSelection::all();
    }
    bool const latest = has("latestTime");
    if (has("time")) {
        return TimeSelection::parse(values_["time"].as<std::string>(), latest);
    }
    return latest ? TimeSelection::latest() : TimeSelection::all();
}

bool CommandLine::has(std::string const& name) const
{
    auto const found = values_.find(name);
    if (found == values_.end() || found->second.defaulted()) {
        return false;
    }
    // A switch given on the command line is stored as true.
    if (bool const* flag = boost::any_cast<bool>(&found->second.value())) {
        return *flag;
    }
    return true;
}

}  // namespace dem::caseio
