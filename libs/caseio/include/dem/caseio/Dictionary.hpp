#pragma once
/// \file Dictionary.hpp
/// An OpenFOAM-syntax dictionary (docs/user/case-format.md, "Dictionaries"): read from a case file, looked
/// up with typed, range-checked accessors, and written back.
///
/// Syntax: an optional `FoamFile { ... }` header, `keyword value;` entries whose value is one or
/// more tokens (words, numbers such as `1e6`, `8e+05`, `-3`, "quoted strings", parenthesised
/// lists `(0 0 -9.81)`, possibly nested), sub-dictionaries `name { ... }`, and `//` and `/* */`
/// comments. Every entry remembers its line, so every complaint names `file:line`, what was
/// expected and what was found, as an InputError:
///
///     system/controlDict:7: expected a number for 'deltaT', found 'abc'
///     constant/capillaryProperties:3: unknown model 'richfeu' for 'model'; valid: none, richefeu
///     system/controlDict: missing keyword 'endTime'
///
/// Every lookup (found() included) records the keyword as known to the application, so that
/// warnUnknown() can point out entries that nobody asked for, with the nearest known keyword.
/// Lookups are const but record what was asked for: do not look up one Dictionary from several
/// threads at once.

#include "dem/caseio/InputError.hpp"
#include "dem/caseio/Range.hpp"

#include <Eigen/Core>

#include <concepts>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <iosfwd>
#include <limits>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace dem::caseio {

namespace detail {
class DictionaryParser;
}

class Dictionary {
public:
    using Range = caseio::Range;

    /// An empty dictionary, to be filled with set() and written; messages call it "dictionary".
    Dictionary();

    /// An empty dictionary that messages call `displayName`.
    explicit Dictionary(std::string displayName);

    /// Reads and parses `file`. Messages name it `displayName` ("constant/gravity"), or the path
    /// as given when that is empty. A file that cannot be read is an InputError
    /// ("constant/gravity: cannot open file ...").
    static Dictionary read(std::filesystem::path const& file, std::string displayName = "");

    /// Parses dictionary `text`; messages name it `displayName`.
    static Dictionary parse(std::string_view text, std::string displayName);

    /// The name messages use for the file this dictionary came from ("constant/gravity").
    std::string const& name() const { return name_; }

    /// Where this dictionary sits in its file: "" at the top, "compaction" for a sub-dictionary,
    /// "compaction/walls" one further down.
    std::string const& scope() const { return scope_; }

    /// The line of this sub-dictionary's keyword (0 for a whole file).
    int line() const { return line_; }

    // ---- Looking up ---------------------------------------------------------------------------

    /// True if `key` is an entry (a value or a sub-dictionary). The FoamFile header is not.
    bool found(std::string_view key) const;

    /// True if `key` is a sub-dictionary entry; false if it is a value or absent.
    bool isSubDict(std::string_view key) const;

    /// The line of entry `key`; InputError if absent.
    int lineOf(std::string_view key) const;

    /// The keywords of the entries, in file order (the FoamFile header excluded). Does not mark
    /// them as known.
    std::vector<std::string> keys() const;

    /// Entry `key` as one number inside `range`.
    double scalar(std::string_view key, Range range = {}) const;
    /// scalar(key, range), or `fallback` if the entry is absent.
    double scalarOr(std::string_view key, double fallback, Range range = {}) const;

    /// Entry `key` as an exact integer inside `range` ("100", "1e6"; not "2.5").
    std::int64_t integer(std::string_view key, Range range = {}) const;
    /// integer(key, range), or `fallback` if the entry is absent.
    std::int64_t integerOr(std::string_view key, std::int64_t fallback, Range range = {}) const;

    /// Entry `key` as a switch: yes/no, on/off, true/false.
    bool boolean(std::string_view key) const;
    /// boolean(key), or `fallback` if the entry is absent.
    bool booleanOr(std::string_view key, bool fallback) const;

    /// Entry `key` as one word (or one quoted string, returned without its quotes).
    std::string word(std::string_view key) const;
    /// word(key), or `fallback` if the entry is absent.
    std::string wordOr(std::string_view key, std::string fallback) const;

    /// Entry `key` as one of the words in `valid`; anything else is an InputError that lists
    /// them ("unknown model 'richfeu' for 'model'; valid: none, richefeu"). The noun is "model"
    /// for a key named `model` or ending in `Model`, and "value" otherwise.
    std::string choice(std::string_view key, std::vector<std::string> const& valid) const;
    /// choice(key, valid), or `fallback` if the entry is absent.
    std::string choiceOr(std::string_view key, std::string fallback,
                         std::vector<std::string> const& valid) const;

    /// Entry `key` as exactly three numbers in parentheses: `(0 0 -9.81)`.
    Eigen::Vector3d vector(std::string_view key) const;
    /// vector(key), or `fallback` if the entry is absent.
    Eigen::Vector3d vectorOr(std::string_view key, Eigen::Vector3d const& fallback) const;

    /// Entry `key` as a parenthesised list of numbers of any length: `(0.0286 0.0286)`, `()`.
    /// OpenFOAM's sized form `2(0.0286 0.0286)` is accepted when the size matches.
    std::vector<double> scalarList(std::string_view key) const;
    /// scalarList(key), or `fallback` if the entry is absent.
    std::vector<double> scalarListOr(std::string_view key, std::vector<double> fallback) const;

    /// Sub-dictionary `key` ("compaction { ... }").
    Dictionary const& subDict(std::string_view key) const;

    /// The value of entry `key` as written (tokens separated by single spaces), for messages.
    std::string valueText(std::string_view key) const;

    /// An InputError about entry `key`, located at its line: "<file>:<line>: <message>". For
    /// checks that involve several entries ("'dMax' must be >= 'dMin'").
    InputError errorAt(std::string_view key, std::string const& message) const;

    /// Prints one warning for every entry that no lookup asked for, recursing into the
    /// sub-dictionaries that were looked up:
    ///     Warning: constant/granularProperties:7: unknown keyword 'kappn'; did you mean 'kn'?
    /// The suggestion is the nearest known keyword (asked for, or in `alsoKnown`), left out when
    /// none is close. Returns the number of warnings.
    std::size_t warnUnknown(std::ostream& out, std::vector<std::string> const& alsoKnown = {}) const;

    // ---- Building and writing -----------------------------------------------------------------

    /// Sets entry `key` (replacing its value in place, or appending a new entry).
    /// Numbers are written so that they read back bit for bit; non-finite numbers are refused.
    Dictionary& set(std::string_view key, double value);
    Dictionary& set(std::string_view key, std::int64_t value);
    /// Any other integer type (int, std::size_t, ...), written as an integer; an unsigned value
    /// beyond the int64 range is refused (std::out_of_range).
    template <std::integral Integer>
        requires(!std::same_as<Integer, bool> && !std::same_as<Integer, std::int64_t>)
    Dictionary& set(std::string_view key, Integer value)
    {
        if constexpr (std::is_unsigned_v<Integer>) {
            if (value > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max())) {
                throw std::out_of_range("integer value for '" + std::string(key) +
                                        "' exceeds the int64 range");
            }
        }
        return set(key, static_cast<std::int64_t>(value));
    }
    /// A switch, written `yes` or `no`.
    Dictionary& set(std::string_view key, bool value);
    /// A word; written in quotes when it is not a plain word (spaces, punctuation, empty).
    Dictionary& set(std::string_view key, std::string const& value);
    Dictionary& set(std::string_view key, char const* value);
    /// A vector `(x y z)`.
    Dictionary& set(std::string_view key, Eigen::Vector3d const& value);
    /// A list of numbers `(a b ...)`.
    Dictionary& set(std::string_view key, std::vector<double> const& value);
    /// A sub-dictionary.
    Dictionary& set(std::string_view key, Dictionary const& value);

    /// The dictionary as an OpenFOAM file: a FoamFile header (version 2.0; format ascii;
    /// class dictionary; location "<location>"; object <objectName>), then the entries.
    std::string toString(std::string const& objectName, std::string const& location) const;

    /// Writes toString(objectName, location) to `file` atomically (writeFileAtomically).
    void write(std::filesystem::path const& file, std::string const& objectName,
               std::string const& location) const;

private:
    friend class detail::DictionaryParser;

    /// One token of a value, as the file spelt it.
    struct Token {
        enum class Kind { word, string, openParen, closeParen };
        Kind kind = Kind::word;
        std::string text;  ///< for a string: the content without quotes, escapes resolved
        int line = 0;
    };

    /// One `keyword value;` or `keyword { ... }` entry.
    struct Entry {
        std::string keyword;
        int line = 0;
        std::vector<Token> value;               ///< empty for a sub-dictionary
        std::vector<Dictionary> subDictionary;  ///< exactly one element for a sub-dictionary
        bool isSubDictionary() const { return !subDictionary.empty(); }
    };

    Entry const* lookUp(std::string_view key) const;
    Entry const& require(std::string_view key) const;
    Entry const* findEntry(std::string_view key) const;
    Entry& entryToSet(std::string_view key);
    Dictionary& setTokens(std::string_view key, std::vector<Token> tokens);

    std::string location(Entry const& entry) const;
    std::string label(std::string_view key) const;
    [[noreturn]] void fail(Entry const& entry, std::string const& message) const;
    Token const& singleToken(Entry const& entry, std::string const& expected) const;
    std::vector<double> numberList(Entry const& entry, std::string const& expected,
                                   std::string const& itemName) const;
    double number(Entry const& entry, Token const& token, std::string const& role) const;
    void checkRange(Entry const& entry, Token const& token, double value, Range const& range) const;
    void rebase(std::string const& name, std::string const& scope);
    std::size_t warnUnknownEntries(std::ostream& out,
                                   std::vector<std::string> const& candidates) const;
    void writeEntries(std::string& out, int depth) const;

    /// The tokens as a file spells them ("(0 0 -9.81)", "\"a b\""), cut to `maxLength`
    /// characters with "..." for messages.
    static std::string spell(std::vector<Token> const& tokens,
                             std::size_t maxLength = std::string::npos);
    static std::string spell(Token const& token);

    std::string name_;
    std::string scope_;
    int line_ = 0;
    std::vector<Entry> entries_;
    mutable std::vector<std::string> known_;
};

}  // namespace dem::caseio
