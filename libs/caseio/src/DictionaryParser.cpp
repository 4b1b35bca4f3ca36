// Reading dictionaries: Dictionary::read, Dictionary::parse and the recursive-descent parser that
// turns the lexer's tokens into entries, with a located message for every malformed construct.

#include "dem/caseio/Dictionary.hpp"
#include "dem/caseio/InputFile.hpp"

#include "Lexer.hpp"

#include <sstream>

namespace dem::caseio {

namespace detail {

/// Builds a Dictionary from the tokens of one file.
///
/// file    := entry* end
/// entry   := word '{' entry* '}' [';']  |  word value ';'
/// value   := (word | string | '(' value* ')')+       (parentheses balanced)
class DictionaryParser {
public:
    DictionaryParser(std::vector<LexToken> tokens, std::string const& displayName)
        : tokens_(std::move(tokens)), name_(displayName)
    {
    }

    Dictionary parseFile()
    {
        Dictionary dictionary(name_);
        parseBody(dictionary, 0, nullptr, "");
        return dictionary;
    }

private:
    /// Sub-dictionaries nested deeper than this are refused (rather than recursing without bound
    /// on a malicious or garbled file).
    static constexpr int maxDepth = 64;

    LexToken const& peek() const { return tokens_[position_]; }
    LexToken const& take() { return tokens_[position_++]; }

    [[noreturn]] void fail(int line, std::string const& message) const
    {
        throw InputError(oneLine(name_ + ":" + std::to_string(line) + ": " + message));
    }

    /// Entries until the '}' that closes `openBrace` (or the end of the file at the top level).
    void parseBody(Dictionary& dictionary, int depth, LexToken const* openBrace,
                   std::string const& keyword)
    {
        while (true) {
            LexToken const& token = peek();
            switch (token.kind) {
            case LexToken::Kind::end:
                if (openBrace != nullptr) {
                    fail(openBrace->line, "unbalanced '{' of sub-dictionary '" + keyword +
                                              "': missing '}' before the end of the file");
                }
                return;
            case LexToken::Kind::closeBrace:
                if (openBrace == nullptr) {
                    fail(token.line, "unbalanced '}': no sub-dictionary is open here");
                }
                take();
                if (peek().kind == LexToken::Kind::semicolon) {
                    take();  // "name { ... };" is tolerated
                }
                return;
            case LexToken::Kind::semicolon:
                fail(token.line, "unexpected ';' where a keyword was expected");
            case LexToken::Kind::openBrace:
                fail(token.line, "unexpected '{' where a keyword was expected; a sub-dictionary "
                                 "is written 'name { ... }'");
            case LexToken::Kind::openParen:
            case LexToken::Kind::closeParen:
                fail(token.line, "expected a keyword, found '" + token.text + "'");
            case LexToken::Kind::string:
                fail(token.line, "expected a keyword, found the quoted string \"" + token.text +
                                     "\"");
            case LexToken::Kind::word:
                parseEntry(dictionary, depth);
                break;
            }
        }
    }

    void parseEntry(Dictionary& dictionary, int depth)
    {
        LexToken const keyword = take();
        if (keyword.text.front() == '#') {
            fail(keyword.line, "directive '" + keyword.text + "' is not supported; write the "
                               "entries out in full");
        }
        bool const isHeader = depth == 0 && keyword.text == "FoamFile";
        if (!isHeader) {
            if (Dictionary::Entry const* first = dictionary.findEntry(keyword.text)) {
                fail(keyword.line, "duplicate keyword '" + keyword.text + "' (first at line " +
                                       std::to_string(first->line) + ")");
            }
        }
        Dictionary::Entry entry;
        entry.keyword = keyword.text;
        entry.line = keyword.line;
        if (peek().kind == LexToken::Kind::openBrace) {
            LexToken const openBrace = take();
            if (depth + 1 > maxDepth) {
                fail(openBrace.line, "sub-dictionaries nested more than " +
                                         std::to_string(maxDepth) + " deep");
            }
            Dictionary child(name_);
            child.scope_ = dictionary.scope_.empty() ? keyword.text
                                                     : dictionary.scope_ + "/" + keyword.text;
            child.line_ = keyword.line;
            parseBody(child, depth + 1, &openBrace, keyword.text);
            if (isHeader) {
                if (seenHeader_) {
                    fail(keyword.line, "duplicate 'FoamFile' header");
                }
                seenHeader_ = true;
                return;  // the header describes the file; it holds no data for lookups
            }
            entry.subDictionary.push_back(std::move(child));
        } else {
            entry.value = parseValue(keyword);
        }
        dictionary.entries_.push_back(std::move(entry));
    }

    /// The tokens after `keyword` up to its ';' (consumed).
    std::vector<Dictionary::Token> parseValue(LexToken const& keyword)
    {
        std::string const& key = keyword.text;
        std::vector<Dictionary::Token> value;
        std::vector<int> openParenLines;
        int lastLine = keyword.line;
        while (true) {
            LexToken const& token = peek();
            switch (token.kind) {
            case LexToken::Kind::end:
                if (!openParenLines.empty()) {
                    fail(openParenLines.back(), "unbalanced '(' in the value of '" + key +
                                                    "': missing ')' before the end of the file");
                }
                if (value.empty()) {
                    fail(keyword.line, "expected a value and ';' after keyword '" + key +
                                           "', found the end of the file");
                }
                fail(lastLine, "expected ';' after the value of '" + key + "'");
            case LexToken::Kind::semicolon:
                if (!openParenLines.empty()) {
                    fail(token.line, "unbalanced '(' in the value of '" + key +
                                         "' (opened at line " +
                                         std::to_string(openParenLines.back()) +
                                         "): expected ')' before ';'");
                }
                if (value.empty()) {
                    fail(token.line, "empty value for '" + key + "'; expected '" + key +
                                         " <value>;'");
                }
                take();
                return value;
            case LexToken::Kind::closeBrace:
                if (!openParenLines.empty()) {
                    fail(openParenLines.back(), "unbalanced '(' in the value of '" + key +
                                                    "': missing ')'");
                }
                if (value.empty()) {
                    fail(keyword.line, "expected a value and ';' after keyword '" + key +
                                           "', found '}'");
                }
                fail(lastLine, "expected ';' after the value of '" + key + "'");
            case LexToken::Kind::openBrace:
                fail(token.line, "unexpected '{' in the value of '" + key +
                                     "'; a sub-dictionary is written '" + key + " { ... }'");
            case LexToken::Kind::closeParen:
                if (openParenLines.empty()) {
                    fail(token.line, "unbalanced ')' in the value of '" + key + "'");
                }
                openParenLines.pop_back();
                value.push_back({Dictionary::Token::Kind::closeParen, ")", token.line});
                break;
            case LexToken::Kind::openParen:
            case LexToken::Kind::word:
            case LexToken::Kind::string:
                // A value that runs on to a new line outside any parentheses is, in practice, a
                // forgotten ';' ("mu 0.4" then "kn 1e6;" on the next line).
                if (openParenLines.empty() && !value.empty() && token.line > lastLine &&
                    token.kind != LexToken::Kind::openParen) {
                    fail(lastLine, "expected ';' after the value of '" + key + "'");
                }
                if (token.kind == LexToken::Kind::openParen) {
                    openParenLines.push_back(token.line);
                    value.push_back({Dictionary::Token::Kind::openParen, "(", token.line});
                } else {
                    value.push_back({token.kind == LexToken::Kind::word
                                         ? Dictionary::Token::Kind::word
                                         : Dictionary::Token::Kind::string,
                                     token.text, token.line});
                }
                break;
            }
            lastLine = take().endLine;
        }
    }

    std::vector<LexToken> tokens_;
    std::string const& name_;
    std::size_t position_ = 0;
    bool seenHeader_ = false;
};

}  // namespace detail

Dictionary Dictionary::parse(std::string_view text, std::string displayName)
{
    std::vector<detail::LexToken> tokens = detail::tokenize(text, displayName);
    return detail::DictionaryParser(std::move(tokens), displayName).parseFile();
}

Dictionary Dictionary::read(std::filesystem::path const& file, std::string displayName)
{
    if (displayName.empty()) {
        displayName = file.string();
    }
    // A dictionary is a few kilobytes; anything this big is the wrong file.
    std::string const text = readInputFile(file, displayName, 64u << 20, "a dictionary");
    // A UTF-8 byte-order mark, which some editors put first, is no keyword.
    constexpr std::string_view byteOrderMark = "\xEF\xBB\xBF";
    std::string_view body(text);
    if (body.starts_with(byteOrderMark)) body.remove_prefix(byteOrderMark.size());
    return parse(body, std::move(displayName));
}

}  // namespace dem::caseio
