// Looking up and setting dictionary entries, and the messages for values of the wrong kind.

#include "dem/caseio/Dictionary.hpp"

#include "EditDistance.hpp"
#include "Lexer.hpp"
#include "NumberText.hpp"

#include <algorithm>
#include <array>
#include <ostream>
#include <utility>

namespace dem::caseio {

namespace {

std::string joined(std::vector<std::string> const& words, std::string const& separator)
{
    std::string out;
    for (std::size_t i = 0; i < words.size(); ++i) {
        out += (i == 0 ? "" : separator) + words[i];
    }
    return out;
}

/// True if `text` can be written as a bare word and read back as the same single word token.
bool isPlainWord(std::string_view text)
{
    if (text.empty() || text.front() == '#') {
        return false;
    }
    if (text.find("//") != std::string_view::npos || text.find("/*") != std::string_view::npos) {
        return false;
    }
    return std::none_of(text.begin(), text.end(), detail::isWordDelimiter);
}

bool hasControlCharacter(std::string_view text)
{
    return std::any_of(text.begin(), text.end(), [](char c) {
        auto const byte = static_cast<unsigned char>(c);
        return (byte < 0x20 && c != '\n' && c != '\t') || byte == 0x7F;
    });
}

/// "model" for a key that names a model ("model", "cohesionModel"), "value" otherwise.
std::string choiceNoun(std::string_view key)
{
    bool const isModel = key == "model" ||
                         (key.size() > 5 && key.substr(key.size() - 5) == "Model");
    return isModel ? "model" : "value";
}

struct SwitchWord {
    std::string_view word;
    bool value;
};

constexpr std::array<SwitchWord, 6> switchWords{{
    {"yes", true}, {"no", false}, {"on", true}, {"off", false}, {"true", true}, {"false", false},
}};

}  // namespace

Dictionary::Dictionary() : name_("dictionary") {}

Dictionary::Dictionary(std::string displayName) : name_(std::move(displayName)) {}

// ---- Entries ------------------------------------------------------------------------------------

Dictionary::Entry const* Dictionary::findEntry(std::string_view key) const
{
    for (Entry const& entry : entries_) {
        if (entry.keyword == key) {
            return &entry;
        }
    }
    return nullptr;
}

Dictionary::Entry const* Dictionary::lookUp(std::string_view key) const
{
    if (std::find(known_.begin(), known_.end(), key) == known_.end()) {
        known_.emplace_back(key);
    }
    return findEntry(key);
}

Dictionary::Entry const& Dictionary::require(std::string_view key) const
{
    if (Entry const* entry = lookUp(key)) {
        return *entry;
    }
    if (scope_.empty()) {
        throw InputError(name_ + ": missing keyword '" + std::string(key) + "'");
    }
    throw InputError(name_ + ":" + std::to_string(line_) + ": missing keyword '" +
                     std::string(key) + "' in sub-dictionary '" + scope_ + "'");
}

std::string Dictionary::location(Entry const& entry) const
{
    return entry.line > 0 ? name_ + ":" + std::to_string(entry.line) : name_;
}

std::string Dictionary::label(std::string_view key) const
{
    std::string out = "'";
    out += key;
    out += "'";
    if (!scope_.empty()) {
        out += " in '" + scope_ + "'";
    }
    return out;
}

void Dictionary::fail(Entry const& entry, std::string const& message) const
{
    throw InputError(detail::oneLine(location(entry) + ": " + message));
}

std::string Dictionary::spell(Token const& token)
{
    if (token.kind != Token::Kind::string) {
        return token.text;
    }
    std::string out = "\"";
    for (char c : token.text) {
        if (c == '"' || c == '\\') {
            out += '\\';
        }
        out += c;
    }
    return out + "\"";
}

std::string Dictionary::spell(std::vector<Token> const& tokens, std::size_t maxLength)
{
    std::string out;
    for (std::size_t i = 0; i < tokens.size(); ++i) {
        bool const afterOpen = i > 0 && tokens[i - 1].kind == Token::Kind::openParen;
        bool const isClose = tokens[i].kind == Token::Kind::closeParen;
        if (i > 0 && !afterOpen && !isClose) {
            out += ' ';
        }
        out += spell(tokens[i]);
    }
    if (out.size() > maxLength) {
        out = out.substr(0, maxLength) + "...";
    }
    return out;
}

// ---- Lookups ------------------------------------------------------------------------------------

bool Dictionary::found(std::string_view key) const
{
    return lookUp(key) != nullptr;
}

bool Dictionary::isSubDict(std::string_view key) const
{
    Entry const* entry = lookUp(key);
    return entry != nullptr && entry->isSubDictionary();
}

int Dictionary::lineOf(std::string_view key) const
{
    return require(key).line;
}

std::vector<std::string> Dictionary::keys() const
{
    std::vector<std::string> out;
    out.reserve(entries_.size());
    for (Entry const& entry : entries_) {
        out.push_back(entry.keyword);
    }
    return out;
}

/// Messages quote at most this many characters of a value.
constexpr std::size_t quotedValueLength = 60;

Dictionary::Token const& Dictionary::singleToken(Entry const& entry,
                                                 std::string const& expected) const
{
    if (entry.isSubDictionary()) {
        fail(entry, "expected " + expected + " for " + label(entry.keyword) +
                        ", found a sub-dictionary");
    }
    bool const single = entry.value.size() == 1 &&
                        entry.value.front().kind != Token::Kind::openParen &&
                        entry.value.front().kind != Token::Kind::closeParen;
    if (!single) {
        fail(entry, "expected " + expected + " for " + label(entry.keyword) + ", found '" +
                        spell(entry.value, quotedValueLength) + "'");
    }
    return entry.value.front();
}

double Dictionary::number(Entry const& entry, Token const& token, std::string const& role) const
{
    if (token.kind == Token::Kind::string) {
        fail(entry, "expected a number " + role + ", found the quoted string " + spell(token));
    }
    detail::ParsedReal const parsed = detail::parseReal(token.text);
    switch (parsed.status) {
    case detail::NumberStatus::ok:
        return parsed.value;
    case detail::NumberStatus::outOfRange:
        fail(entry, "number '" + token.text + "' " + role +
                        " is out of range: a double holds magnitudes from 4.9e-324 to 1.8e308");
    default:
        fail(entry, "expected a number " + role + ", found '" + token.text + "'");
    }
}

void Dictionary::checkRange(Entry const& entry, Token const& token, double value,
                            Range const& range) const
{
    if (!range.contains(value)) {
        fail(entry, label(entry.keyword) + " must be " + range.describe() + ", found " +
                        token.text);
    }
}

double Dictionary::scalar(std::string_view key, Range range) const
{
    Entry const& entry = require(key);
    Token const& token = singleToken(entry, "a number");
    double const value = number(entry, token, "for " + label(key));
    checkRange(entry, token, value, range);
    return value;
}

double Dictionary::scalarOr(std::string_view key, double fallback, Range range) const
{
    return found(key) ? scalar(key, range) : fallback;
}

std::int64_t Dictionary::integer(std::string_view key, Range range) const
{
    Entry const& entry = require(key);
    Token const& token = singleToken(entry, "an integer");
    if (token.kind == Token::Kind::string) {
        fail(entry, "expected an integer for " + label(key) + ", found the quoted string " +
                        spell(token));
    }
    detail::ParsedInteger const parsed = detail::parseInteger(token.text);
    switch (parsed.status) {
    case detail::NumberStatus::ok:
        break;
    case detail::NumberStatus::outOfRange:
        fail(entry, "integer '" + token.text + "' for " + label(key) +
                        " is out of range: at most 9223372036854775807 in magnitude");
    default:
        fail(entry, "expected an integer for " + label(key) + ", found '" + token.text + "'");
    }
    checkRange(entry, token, static_cast<double>(parsed.value), range);
    return parsed.value;
}

std::int64_t Dictionary::integerOr(std::string_view key, std::int64_t fallback, Range range) const
{
    return found(key) ? integer(key, range) : fallback;
}

bool Dictionary::boolean(std::string_view key) const
{
    constexpr char const* expected = "a switch (yes/no, on/off, true/false)";
    Entry const& entry = require(key);
    Token const& token = singleToken(entry, expected);
    for (SwitchWord const& candidate : switchWords) {
        if (token.text == candidate.word) {
            return candidate.value;
        }
    }
    fail(entry, std::string("expected ") + expected + " for " + label(key) + ", found '" +
                    token.text + "'");
}

bool Dictionary::booleanOr(std::string_view key, bool fallback) const
{
    return found(key) ? boolean(key) : fallback;
}

std::string Dictionary::word(std::string_view key) const
{
    Entry const& entry = require(key);
    return singleToken(entry, "a word").text;
}

std::string Dictionary::wordOr(std::string_view key, std::string fallback) const
{
    return found(key) ? word(key) : fallback;
}

std::string Dictionary::choice(std::string_view key, std::vector<std::string> const& valid) const
{
    std::string value = word(key);
    if (std::find(valid.begin(), valid.end(), value) == valid.end()) {
        fail(require(key), "unknown " + choiceNoun(key) + " '" + value + "' for " + label(key) +
                               "; valid: " + joined(valid, ", "));
    }
    return value;
}

std::string Dictionary::choiceOr(std::string_view key, std::string fallback,
                                 std::vector<std::string> const& valid) const
{
    return found(key) ? choice(key, valid) : fallback;
}

std::vector<double> Dictionary::numberList(Entry const& entry, std::string const& expected,
                                           std::string const& itemName) const
{
    auto const notAList = [&] {
        fail(entry, "expected " + expected + " for " + label(entry.keyword) + ", found " +
                        (entry.isSubDictionary()
                             ? std::string("a sub-dictionary")
                             : "'" + spell(entry.value, quotedValueLength) + "'"));
    };
    if (entry.isSubDictionary()) {
        notAList();
    }
    std::vector<Token> const& tokens = entry.value;
    // An optional size in front, OpenFOAM style: 2(0.1 0.2).
    std::size_t const open = tokens.front().kind == Token::Kind::word ? 1 : 0;
    if (tokens.size() < open + 2 || tokens[open].kind != Token::Kind::openParen ||
        tokens.back().kind != Token::Kind::closeParen) {
        notAList();
    }
    std::vector<double> values;
    for (std::size_t i = open + 1; i + 1 < tokens.size(); ++i) {
        Token const& token = tokens[i];
        std::string const role =
            "as " + itemName + " " + std::to_string(values.size() + 1) + " of " + label(entry.keyword);
        if (token.kind == Token::Kind::openParen || token.kind == Token::Kind::closeParen) {
            fail(entry, "expected a number " + role + ", found a nested list in '" +
                            spell(tokens, quotedValueLength) + "'");
        }
        values.push_back(number(entry, token, role));
    }
    if (open == 1) {
        detail::ParsedInteger const size = detail::parseInteger(tokens.front().text);
        if (size.status != detail::NumberStatus::ok) {
            notAList();
        }
        if (size.value != static_cast<std::int64_t>(values.size())) {
            fail(entry, "list " + label(entry.keyword) + " declares " + tokens.front().text +
                            " entries but holds " + std::to_string(values.size()));
        }
    }
    return values;
}

Eigen::Vector3d Dictionary::vector(std::string_view key) const
{
    constexpr char const* expected = "a vector (x y z)";
    Entry const& entry = require(key);
    std::vector<double> const values = numberList(entry, expected, "component");
    if (values.size() != 3) {
        fail(entry, std::string("expected ") + expected + " for " + label(key) + ", found '" +
                        spell(entry.value, quotedValueLength) + "' with " +
                        std::to_string(values.size()) + " component" +
                        (values.size() == 1 ? "" : "s"));
    }
    return {values[0], values[1], values[2]};
}

Eigen::Vector3d Dictionary::vectorOr(std::string_view key, Eigen::Vector3d const& fallback) const
{
    return found(key) ? vector(key) : fallback;
}

std::vector<double> Dictionary::scalarList(std::string_view key) const
{
    return numberList(require(key), "a list of numbers (a b ...)", "entry");
}

std::vector<double> Dictionary::scalarListOr(std::string_view key,
                                             std::vector<double> fallback) const
{
    return found(key) ? scalarList(key) : fallback;
}

Dictionary const& Dictionary::subDict(std::string_view key) const
{
    Entry const& entry = require(key);
    if (!entry.isSubDictionary()) {
        fail(entry, "expected a sub-dictionary " + label(key) + " { ... }, found the value '" +
                        spell(entry.value, quotedValueLength) + "'");
    }
    return entry.subDictionary.front();
}

std::string Dictionary::valueText(std::string_view key) const
{
    Entry const& entry = require(key);
    return entry.isSubDictionary() ? std::string("{ ... }") : spell(entry.value);
}

InputError Dictionary::errorAt(std::string_view key, std::string const& message) const
{
    Entry const* entry = findEntry(key);
    return InputError((entry != nullptr ? location(*entry) : name_) + ": " + message);
}

// ---- Unknown keywords ---------------------------------------------------------------------------

std::size_t Dictionary::warnUnknown(std::ostream& out,
                                    std::vector<std::string> const& alsoKnown) const
{
    std::vector<std::string> candidates = known_;
    candidates.insert(candidates.end(), alsoKnown.begin(), alsoKnown.end());
    return warnUnknownEntries(out, candidates);
}

std::size_t Dictionary::warnUnknownEntries(std::ostream& out,
                                           std::vector<std::string> const& candidates) const
{
    std::size_t warnings = 0;
    for (Entry const& entry : entries_) {
        bool const lookedUp =
            std::find(known_.begin(), known_.end(), entry.keyword) != known_.end();
        if (lookedUp) {
            if (entry.isSubDictionary()) {
                Dictionary const& child = entry.subDictionary.front();
                warnings += child.warnUnknownEntries(out, child.known_);
            }
            continue;
        }
        if (std::find(candidates.begin(), candidates.end(), entry.keyword) != candidates.end()) {
            continue;  // known to the application without being looked up
        }
        out << "Warning: " << location(entry) << ": unknown keyword '" << entry.keyword << "'";
        if (!scope_.empty()) {
            out << " in '" << scope_ << "'";
        }
        if (std::optional<std::string> const suggestion =
                detail::nearestMatch(entry.keyword, candidates)) {
            out << "; did you mean '" << *suggestion << "'?";
        }
        out << '\n';
        ++warnings;
    }
    return warnings;
}

// ---- Setting ------------------------------------------------------------------------------------

Dictionary::Entry& Dictionary::entryToSet(std::string_view key)
{
    if (!isPlainWord(key)) {
        throw std::invalid_argument("'" + std::string(key) + "' cannot be a dictionary keyword");
    }
    for (Entry& entry : entries_) {
        if (entry.keyword == key) {
            entry.value.clear();
            entry.subDictionary.clear();
            return entry;
        }
    }
    entries_.push_back(Entry{std::string(key), 0, {}, {}});
    return entries_.back();
}

Dictionary& Dictionary::setTokens(std::string_view key, std::vector<Token> tokens)
{
    entryToSet(key).value = std::move(tokens);
    return *this;
}

Dictionary& Dictionary::set(std::string_view key, double value)
{
    return setTokens(key, {{Token::Kind::word, detail::shortestText(value), 0}});
}

Dictionary& Dictionary::set(std::string_view key, std::int64_t value)
{
    return setTokens(key, {{Token::Kind::word, std::to_string(value), 0}});
}

Dictionary& Dictionary::set(std::string_view key, bool value)
{
    return setTokens(key, {{Token::Kind::word, value ? "yes" : "no", 0}});
}

Dictionary& Dictionary::set(std::string_view key, std::string const& value)
{
    if (hasControlCharacter(value) || !detail::isValidUtf8(value)) {
        throw std::invalid_argument("the value of '" + std::string(key) +
                                    "' holds a control character or invalid UTF-8");
    }
    Token::Kind const kind = isPlainWord(value) ? Token::Kind::word : Token::Kind::string;
    return setTokens(key, {{kind, value, 0}});
}

Dictionary& Dictionary::set(std::string_view key, char const* value)
{
    return set(key, std::string(value));
}

Dictionary& Dictionary::set(std::string_view key, Eigen::Vector3d const& value)
{
    return set(key, std::vector<double>{value.x(), value.y(), value.z()});
}

Dictionary& Dictionary::set(std::string_view key, std::vector<double> const& value)
{
    std::vector<Token> tokens{{Token::Kind::openParen, "(", 0}};
    for (double component : value) {
        tokens.push_back({Token::Kind::word, detail::shortestText(component), 0});
    }
    tokens.push_back({Token::Kind::closeParen, ")", 0});
    return setTokens(key, std::move(tokens));
}

Dictionary& Dictionary::set(std::string_view key, Dictionary const& value)
{
    Dictionary child = value;  // copied first: `value` may be a part of *this
    Entry& entry = entryToSet(key);
    child.rebase(name_, scope_.empty() ? entry.keyword : scope_ + "/" + entry.keyword);
    child.line_ = entry.line;
    entry.subDictionary.push_back(std::move(child));
    return *this;
}

void Dictionary::rebase(std::string const& name, std::string const& scope)
{
    name_ = name;
    scope_ = scope;
    for (Entry& entry : entries_) {
        if (entry.isSubDictionary()) {
            entry.subDictionary.front().rebase(name, scope + "/" + entry.keyword);
        }
    }
}

}  // namespace dem::caseio
