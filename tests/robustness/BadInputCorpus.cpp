// The bad-input corpus (issue 7): every entry of data/corpus.txt is a small edit of a good case
// (the format is described at the top of that file). Run as a user would run the application,
// each must exit 1 with exactly one line on stderr naming the file and what is wrong, never
// crash, and leave every file of the case as it was. etc/robustness/runCorpus runs the same
// corpus against another build (AddressSanitizer) from the command line.

#include "RobustnessSupport.hpp"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <functional>
#include <map>
#include <random>
#include <sys/wait.h>
#include <vector>

namespace {

namespace fs = std::filesystem;
using dem::test::Outcome;
using dem::test::readText;
using dem::test::snapshot;
using dem::test::TemporaryCase;
using dem::test::writeText;

struct Edit {
    std::string file, action, find, replace;
};

struct Entry {
    std::string name, application, base;
    std::vector<Edit> edits;
    std::string expect;
    int line = 0;
    std::string source;  ///< corpus.txt or hostile.txt
};

std::string trim(std::string s) {
    auto const first = s.find_first_not_of(" \t");
    if (first == std::string::npos) return {};
    return s.substr(first, s.find_last_not_of(" \t") - first + 1);
}

/// \\n, \\t, \\r and \\xHH (one byte).
std::string unescape(std::string const& s) {
    std::string out;
    for (std::size_t i = 0; i < s.size(); ++i) {
        char const next = i + 1 < s.size() ? s[i + 1] : '\0';
        if (s[i] == '\\' && (next == 'n' || next == 't' || next == 'r')) {
            out += next == 'n' ? '\n' : next == 't' ? '\t' : '\r';
            ++i;
        } else if (s[i] == '\\' && next == 'x' && i + 3 < s.size() && std::isxdigit(static_cast<unsigned char>(s[i + 2])) &&
                   std::isxdigit(static_cast<unsigned char>(s[i + 3]))) {
            out += static_cast<char>(std::stoi(s.substr(i + 2, 2), nullptr, 16));
            i += 3;
        } else {
            out += s[i];
        }
    }
    return out;
}

std::vector<std::string> split(std::string const& s, std::string const& by) {
    std::vector<std::string> parts;
    std::size_t from = 0;
    for (std::size_t at = s.find(by); at != std::string::npos; at = s.find(by, from)) {
        parts.push_back(s.substr(from, at - from));
        from = at + by.size();
    }
    parts.push_back(s.substr(from));
    return parts;
}

/// The entries of data/<source>.
std::vector<Entry> readCorpus(std::string const& source) {
    std::vector<Entry> entries;
    std::istringstream in(readText(fs::path(DEM_TEST_DATA_DIR) / source));
    std::string line;
    for (int number = 1; std::getline(in, line); ++number) {
        std::string const t = trim(line);
        if (t.empty() || t[0] == '#') continue;
        auto fields = split(line, "|");
        if (fields.size() != 8) throw std::runtime_error(source + ":" + std::to_string(number) + ": expected 8 fields");
        for (auto& f : fields) f = trim(f);
        Edit const edit{fields[3], fields[4], unescape(fields[5]), unescape(fields[6])};
        if (!entries.empty() && entries.back().name == fields[0]) {
            entries.back().edits.push_back(edit);
            entries.back().expect = fields[7];
        } else {
            entries.push_back({fields[0], fields[1], fields[2], {edit}, fields[7], number, source});
        }
    }
    return entries;
}

void apply(fs::path const& root, Edit const& e) {
    fs::path const path = root / e.file;
    auto const text = [&] {
        std::string s = readText(path);
        if (s.find(e.find) == std::string::npos) throw std::runtime_error("'" + e.find + "' not in " + e.file);
        return s;
    };
    if (e.action == "replace") {
        std::string s = text();
        s.replace(s.find(e.find), e.find.size(), e.replace);
        writeText(path, s);
    } else if (e.action == "remove") {
        fs::remove_all(path);
    } else if (e.action == "empty") {
        writeText(path, "");
    } else if (e.action == "garbage") {
        std::mt19937 rng(static_cast<std::uint32_t>(std::hash<std::string>()(e.file)));
        std::string bytes(777, '\0');
        for (char& c : bytes) c = static_cast<char>(rng() & 0xff);
        writeText(path, bytes);
    } else if (e.action == "truncate") {
        std::string const s = text();
        writeText(path, s.substr(0, s.find(e.find)));
    } else if (e.action == "append") {
        writeText(path, readText(path) + e.replace);
    } else if (e.action == "write") {
        if (fs::is_directory(path)) fs::remove_all(path);
        writeText(path, e.replace);
    } else if (e.action == "mkdir") {
        fs::remove_all(path);
        fs::create_directories(path);
    } else if (e.action == "data") {
        fs::create_directories(path.parent_path());
        fs::copy_file(fs::path(DEM_TEST_DATA_DIR) / e.find, path, fs::copy_options::overwrite_existing);
    } else if (e.action == "copy") {
        fs::create_directories((root / e.replace).parent_path());
        fs::copy(root / e.find, root / e.replace, fs::copy_options::recursive);
    } else {
        throw std::runtime_error("unknown action " + e.action);
    }
}

class BadInputCorpus : public ::testing::TestWithParam<Entry> {};

TEST_P(BadInputCorpus, OneLineNamingTheFileExitOneCaseUntouched) {
    Entry const& entry = GetParam();
    SCOPED_TRACE(entry.source + ":" + std::to_string(entry.line) + " " + entry.name);
    TemporaryCase c("corpus-" + entry.name);
    fs::path const base = entry.base == "tutorial" ? fs::path(DEM_SOURCE_DIR) / "tutorials" / "binaryCollision"
                                                   : fs::path(DEM_TEST_DATA_DIR) / entry.base;
    for (char const* part : {"system", "constant", "0"}) fs::copy(base / part, c.path() / part, fs::copy_options::recursive);
    for (auto const& e : entry.edits) ASSERT_NO_THROW(apply(c.path(), e));
    auto const before = snapshot(c.path());

    Outcome const o = dem::test::runOnCase(entry.application, c.path());
    std::vector<std::string> wanted;
    std::string named = entry.edits.back().file;
    int expectedStatus = 1;
    for (auto const& part : split(entry.expect, "&&")) {
        std::string const w = trim(part);
        if (w.empty()) continue;
        if (w.rfind("exit ", 0) == 0) expectedStatus = std::stoi(w.substr(5));
        else if (w[0] == '@') named = w.substr(1);
        else wanted.push_back(w);
    }
    EXPECT_EQ(o.status, expectedStatus) << o.err << o.out;
    if (expectedStatus != 1) {
        // An odd input that runs (exit 0) or a numerical failure (exit 3): only its words are held.
        for (auto const& w : wanted) EXPECT_NE((o.out + o.err).find(w), std::string::npos) << "'" << w << "' not in: " << o.err;
        return;
    }
    EXPECT_EQ(std::count(o.err.begin(), o.err.end(), '\n'), 1) << o.err;
    EXPECT_TRUE(!o.err.empty() && o.err.back() == '\n') << o.err;
    if (entry.expect == "no time folder") named = c.path().filename().string();
    wanted.push_back(named);
    for (auto const& w : wanted) EXPECT_NE(o.err.find(w), std::string::npos) << "'" << w << "' not in: " << o.err;
    EXPECT_EQ(snapshot(c.path()), before) << "the case changed";
}

INSTANTIATE_TEST_SUITE_P(Corpus, BadInputCorpus, ::testing::ValuesIn(readCorpus("corpus.txt")),
                         [](::testing::TestParamInfo<Entry> const& param) { return param.param.name; });
// The hostile pass of issue 26 (docs/robustness.md): odd and bad inputs, each with its outcome.
INSTANTIATE_TEST_SUITE_P(Hostile, BadInputCorpus, ::testing::ValuesIn(readCorpus("hostile.txt")),
                         [](::testing::TestParamInfo<Entry> const& param) { return param.param.name; });

TEST(BadInputCorpusSize, AtLeastSixtyEntries) { EXPECT_GE(readCorpus("corpus.txt").size(), 60u); }

TEST(BadInputCorpusSize, NamesAreUniqueAcrossBothFiles) {
    std::map<std::string, std::string> seen;
    for (char const* source : {"corpus.txt", "hostile.txt"}) {
        for (auto const& e : readCorpus(source)) {
            EXPECT_TRUE(seen.emplace(e.name, source).second) << e.name << " in " << source << " and " << seen[e.name];
        }
    }
}

}  // namespace
