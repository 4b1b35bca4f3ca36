#pragma once
/// \file Lexer.hpp
/// Splits the text of an OpenFOAM-syntax dictionary into tokens, dropping whitespace and both
/// kinds of comment. Internal to dem_caseio.

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace dem::caseio::detail {

struct LexToken {
    enum class Kind {
        word,        ///< a keyword, a number or a bare word: everything up to a delimiter
        string,      ///< a "quoted string"; text holds its content, escapes resolved
        openBrace,   ///< {
        closeBrace,  ///< }
        openParen,   ///< (
        closeParen,  ///< )
        semicolon,   ///< ;
        end,         ///< the end of the text (always the last token)
    };
    Kind kind = Kind::end;
    std::string text;
    int line = 0;     ///< 1-based line on which the token starts
    int endLine = 0;  ///< the line on which it ends (later than `line` for a multi-line string)
    std::size_t begin = 0;  ///< byte offset of its first character in the text
    std::size_t end = 0;    ///< byte offset just past its last character (a string's closing quote)
};

/// The tokens of `text`, ending with one `end` token. Throws InputError, prefixed with
/// `displayName` and the line, for a control character or invalid UTF-8 (a binary file), an
/// unterminated comment or an unterminated string.
std::vector<LexToken> tokenize(std::string_view text, std::string const& displayName);

/// `message` with its line breaks written as \n, so that it stays on one line (a quoted string
/// in a message may span lines).
std::string oneLine(std::string message);

/// True if `text` is well-formed UTF-8 (ASCII included).
bool isValidUtf8(std::string_view text);

/// True if `c` ends a bare word: whitespace, one of ;{}()" or a character that tokenize rejects.
bool isWordDelimiter(char c);

}  // namespace dem::caseio::detail
