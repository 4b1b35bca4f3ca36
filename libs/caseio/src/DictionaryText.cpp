// A dictionary file edited entry by entry in its own text (DictionaryText.hpp): the lexer's tokens,
// with their byte offsets, locate each entry; an edit rewrites only the bytes of that entry.

#include "dem/caseio/DictionaryText.hpp"

#include "dem/caseio/InputError.hpp"
#include "dem/caseio/InputFile.hpp"

#include "Lexer.hpp"

#include <algorithm>

namespace dem::caseio {

namespace {

bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\r'; }

std::string_view trimmed(std::string_view s)
{
    while (!s.empty() && (isBlank(s.front()) || s.front() == '\n')) s.remove_prefix(1);
    while (!s.empty() && (isBlank(s.back()) || s.back() == '\n')) s.remove_suffix(1);
    return s;
}

bool isHeader(std::string_view path) { return path == "FoamFile" || path.starts_with("FoamFile/"); }

/// "a/b/c" -> ("a/b", "c").
std::pair<std::string, std::string> splitPath(std::string_view path)
{
    std::size_t const slash = path.rfind('/');
    if (slash == std::string_view::npos) return {"", std::string(path)};
    return {std::string(path.substr(0, slash)), std::string(path.substr(slash + 1))};
}

}  // namespace

DictionaryText::DictionaryText(std::string text, std::string displayName)
    : text_(std::move(text)), name_(std::move(displayName))
{
    (void)dictionary();  // InputError, located, when it does not parse
    scan();
}

DictionaryText DictionaryText::read(std::filesystem::path const& file, std::string displayName)
{
    if (displayName.empty()) displayName = file.string();
    return DictionaryText(readInputFile(file, displayName, 64u << 20, "a dictionary"), displayName);
}

void DictionaryText::scan()
{
    using Kind = detail::LexToken::Kind;
    std::vector<detail::LexToken> const tokens = detail::tokenize(text_, name_);
    spans_.clear();
    std::vector<std::size_t> open;  // the sub-dictionaries being read, as indices into spans_
    std::size_t i = 0;
    while (tokens[i].kind != Kind::end) {
        detail::LexToken const& t = tokens[i];
        if (t.kind == Kind::semicolon) {  // a stray ';' between entries
            ++i;
            continue;
        }
        if (t.kind == Kind::closeBrace) {
            Span& s = spans_[open.back()];
            open.pop_back();
            s.valueEnd = t.begin;
            s.end = t.end;
            if (tokens[++i].kind == Kind::semicolon) s.end = tokens[i++].end;
            continue;
        }
        Span s;
        s.keyword = t.text;
        s.scope = open.empty() ? std::string() : spans_[open.back()].path;
        s.path = s.scope.empty() ? s.keyword : s.scope + "/" + s.keyword;
        s.line = t.line;
        s.begin = t.begin;
        ++i;
        if (tokens[i].kind == Kind::openBrace) {
            s.subDictionary = true;
            s.valueBegin = tokens[i].end;
            ++i;
            open.push_back(spans_.size());
            spans_.push_back(std::move(s));
            continue;
        }
        s.valueBegin = tokens[i].begin;
        int depth = 0;
        while (tokens[i].kind != Kind::end && !(tokens[i].kind == Kind::semicolon && depth == 0)) {
            if (tokens[i].kind == Kind::openParen) ++depth;
            if (tokens[i].kind == Kind::closeParen) --depth;
            s.valueEnd = tokens[i].end;
            ++i;
        }
        s.end = tokens[i].end;
        if (tokens[i].kind == Kind::semicolon) ++i;
        spans_.push_back(std::move(s));
    }
}

DictionaryText::Span const* DictionaryText::find(std::string_view path) const
{
    if (isHeader(path)) return nullptr;
    auto const at = std::find_if(spans_.begin(), spans_.end(), [&](Span const& s) { return s.path == path; });
    return at == spans_.end() ? nullptr : &*at;
}

DictionaryText::Span const& DictionaryText::require(std::string_view path) const
{
    if (Span const* s = find(path)) return *s;
    std::vector<std::string> const known = keywords(splitPath(path).first);
    std::string list;
    for (std::string const& k : known) list += (list.empty() ? "" : ", ") + k;
    throw InputError(name_ + ": no entry '" + std::string(path) + "'" +
                     (list.empty() ? std::string() : "; the entries there: " + list));
}

bool DictionaryText::found(std::string_view path) const { return find(path) != nullptr; }

bool DictionaryText::isSubDict(std::string_view path) const
{
    Span const* s = find(path);
    return s != nullptr && s->subDictionary;
}

std::string DictionaryText::value(std::string_view path) const
{
    Span const& s = require(path);
    return std::string(trimmed(std::string_view(text_).substr(s.valueBegin, s.valueEnd - s.valueBegin)));
}

int DictionaryText::lineOf(std::string_view path) const { return require(path).line; }

std::vector<std::string> DictionaryText::keywords(std::string_view scope) const
{
    if (!scope.empty()) {
        Span const* s = find(scope);
        if (s == nullptr || !s->subDictionary) {
            throw InputError(name_ + ": no sub-dictionary '" + std::string(scope) + "'");
        }
    }
    std::vector<std::string> out;
    for (Span const& s : spans_) {
        if (s.scope == scope && !isHeader(s.path)) out.push_back(s.keyword);
    }
    return out;
}

std::string DictionaryText::checkedValue(std::string_view value, std::string_view path, std::string const& name)
{
    std::string const v(trimmed(value));
    std::string const refusal = name + ": '" + v + "' for '" + std::string(path) +
                                "' is not one dictionary value (a number, a word, a \"quoted string\" or a "
                                "(list), without ';', '{', '}' or a comment)";
    if (v.empty()) throw InputError(name + ": no value given for '" + std::string(path) + "'");
    try {
        Dictionary const d = Dictionary::parse("k " + v + ";\n", name);
        if (d.keys().size() != 1 || d.isSubDict("k")) throw InputError(refusal);
    } catch (InputError const&) {
        throw InputError(refusal);
    }
    return v;
}

void DictionaryText::replaceText(std::string text, std::string const& what)
{
    try {
        (void)Dictionary::parse(text, name_);
    } catch (InputError const& e) {
        throw InputError(name_ + ": " + what + " would leave a file that does not parse (" + e.what() + ")");
    }
    text_ = std::move(text);
    scan();
}

void DictionaryText::set(std::string_view path, std::string_view value)
{
    std::string const v = checkedValue(value, path, name_);
    if (isHeader(path)) throw InputError(name_ + ": the FoamFile header is not an entry to edit");
    if (Span const* s = find(path)) {
        if (s->subDictionary) {
            throw InputError(name_ + ":" + std::to_string(s->line) + ": '" + std::string(path) +
                             "' is a sub-dictionary, not a value; set its entries ('" + std::string(path) + "/KEY')");
        }
        replaceText(text_.substr(0, s->valueBegin) + v + text_.substr(s->valueEnd), "setting '" + std::string(path) + "'");
        return;
    }
    auto const [scope, key] = splitPath(path);
    if (key.empty() || key.find_first_of(" \t\n;{}()\"") != std::string::npos) {
        throw InputError(name_ + ": '" + key + "' is not a keyword");
    }
    Span const* parent = nullptr;
    if (!scope.empty()) {
        parent = find(scope);
        if (parent == nullptr || !parent->subDictionary) {
            throw InputError(name_ + ": no sub-dictionary '" + scope + "' to add '" + key + "' to");
        }
    }
    Span const* last = nullptr;
    for (Span const& s : spans_) {
        if (s.scope == scope && !isHeader(s.path)) last = &s;
    }
    std::string text = text_;
    if (last != nullptr) {
        std::size_t const lineStart = text.rfind('\n', last->begin == 0 ? 0 : last->begin - 1);
        std::size_t const from = lineStart == std::string::npos || last->begin == 0 ? 0 : lineStart + 1;
        std::string indent;
        for (std::size_t k = from; k < last->begin; ++k) indent += isBlank(text[k]) ? text[k] : ' ';
        std::size_t width = key.size() + 1;
        if (!last->subDictionary && text.find('\n', last->begin) >= last->valueBegin) {
            width = std::max(width, last->valueBegin - last->begin);
        }
        std::string const line = indent + key + std::string(width - key.size(), ' ') + v + ";\n";
        std::size_t const eol = text.find('\n', last->end);
        if (eol == std::string::npos) {
            text += "\n" + line;
        } else {
            text.insert(eol + 1, line);
        }
    } else if (parent != nullptr) {
        std::size_t const brace = parent->valueEnd;
        std::size_t const lineStart = text.rfind('\n', brace - 1);
        std::size_t const from = lineStart == std::string::npos ? 0 : lineStart + 1;
        bool const braceAlone = std::all_of(text.begin() + static_cast<std::ptrdiff_t>(from),
                                            text.begin() + static_cast<std::ptrdiff_t>(brace), isBlank);
        if (braceAlone) {
            text.insert(from, text.substr(from, brace - from) + "    " + key + " " + v + ";\n");
        } else {
            text.insert(brace, " " + key + " " + v + "; ");
        }
    } else {
        if (!text.empty() && text.back() != '\n') text += '\n';
        text += key + " " + v + ";\n";
    }
    replaceText(std::move(text), "adding '" + std::string(path) + "'");
}

void DictionaryText::add(std::string_view path, std::string_view value)
{
    if (Span const* s = find(path)) {
        throw InputError(name_ + ":" + std::to_string(s->line) + ": '" + std::string(path) +
                         "' is there already; -set changes it");
    }
    set(path, value);
}

void DictionaryText::remove(std::string_view path)
{
    Span const& s = require(path);
    std::size_t from = s.begin;
    std::size_t to = s.end;
    while (to < text_.size() && isBlank(text_[to])) ++to;
    if (text_.compare(to, 2, "//") == 0) to = std::min(text_.find('\n', to), text_.size());
    std::size_t const lineStart = from == 0 ? std::string::npos : text_.rfind('\n', from - 1);
    std::size_t const start = lineStart == std::string::npos ? 0 : lineStart + 1;
    bool const aloneBefore = std::all_of(text_.begin() + static_cast<std::ptrdiff_t>(start),
                                         text_.begin() + static_cast<std::ptrdiff_t>(from), isBlank);
    if (aloneBefore && (to == text_.size() || text_[to] == '\n')) {
        from = start;
        to = std::min(to + 1, text_.size());
    }
    replaceText(text_.substr(0, from) + text_.substr(to), "removing '" + std::string(path) + "'");
}

}  // namespace dem::caseio
