#include "Lexer.hpp"

#include "dem/caseio/InputError.hpp"

#include <cstdio>

namespace dem::caseio::detail {

namespace {

std::string hexByte(unsigned char byte)
{
    char buffer[8];
    std::snprintf(buffer, sizeof buffer, "0x%02x", static_cast<unsigned>(byte));
    return buffer;
}

/// The length of the well-formed UTF-8 sequence starting at text[i], or 0 if it is not one
/// (overlong forms, surrogates and code points beyond U+10FFFF are rejected).
std::size_t utf8SequenceLength(std::string_view text, std::size_t i)
{
    auto const byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
    unsigned char const lead = byte(i);
    std::size_t length = 0;
    unsigned char secondMin = 0x80;
    unsigned char secondMax = 0xBF;
    if (lead >= 0xC2 && lead <= 0xDF) {
        length = 2;
    } else if (lead >= 0xE0 && lead <= 0xEF) {
        length = 3;
        if (lead == 0xE0) {
            secondMin = 0xA0;
        } else if (lead == 0xED) {
            secondMax = 0x9F;
        }
    } else if (lead >= 0xF0 && lead <= 0xF4) {
        length = 4;
        if (lead == 0xF0) {
            secondMin = 0x90;
        } else if (lead == 0xF4) {
            secondMax = 0x8F;
        }
    } else {
        return 0;
    }
    if (i + length > text.size()) {
        return 0;
    }
    if (byte(i + 1) < secondMin || byte(i + 1) > secondMax) {
        return 0;
    }
    for (std::size_t k = 2; k < length; ++k) {
        if (byte(i + k) < 0x80 || byte(i + k) > 0xBF) {
            return 0;
        }
    }
    return length;
}

/// Rejects text that is not plain UTF-8 text: one message for the first offending byte.
void checkIsText(std::string_view text, std::string const& displayName)
{
    int line = 1;
    for (std::size_t i = 0; i < text.size();) {
        auto const c = static_cast<unsigned char>(text[i]);
        if (c == '\n') {
            ++line;
            ++i;
        } else if (c == '\t' || c == '\r' || (c >= 0x20 && c < 0x7F)) {
            ++i;
        } else if (c < 0x20 || c == 0x7F) {
            throw InputError(displayName + ":" + std::to_string(line) +
                             ": unexpected control character " + hexByte(c) +
                             "; is this a binary file? A dictionary must be plain text");
        } else {
            std::size_t const length = utf8SequenceLength(text, i);
            if (length == 0) {
                throw InputError(displayName + ":" + std::to_string(line) +
                                 ": invalid UTF-8 byte " + hexByte(c) +
                                 "; is this a binary file? A dictionary must be plain text");
            }
            i += length;
        }
    }
}

class Lexer {
public:
    Lexer(std::string_view text, std::string const& displayName)
        : text_(text), displayName_(displayName)
    {
    }

    std::vector<LexToken> run()
    {
        std::vector<LexToken> tokens;
        skipByteOrderMark();
        while (true) {
            skipWhitespaceAndComments();
            if (position_ >= text_.size()) {
                tokens.push_back({LexToken::Kind::end, "", line_, line_, text_.size(), text_.size()});
                return tokens;
            }
            std::size_t const start = position_;
            LexToken token = next();
            token.begin = start;
            token.end = position_;
            tokens.push_back(std::move(token));
        }
    }

private:
    void skipByteOrderMark()
    {
        if (text_.substr(0, 3) == "\xEF\xBB\xBF") {
            position_ = 3;
        }
    }

    bool startsWith(std::string_view prefix) const
    {
        return text_.substr(position_, prefix.size()) == prefix;
    }

    void skipWhitespaceAndComments()
    {
        while (position_ < text_.size()) {
            char const c = text_[position_];
            if (c == '\n') {
                ++line_;
                ++position_;
            } else if (c == ' ' || c == '\t' || c == '\r') {
                ++position_;
            } else if (startsWith("//")) {
                while (position_ < text_.size() && text_[position_] != '\n') {
                    ++position_;
                }
            } else if (startsWith("/*")) {
                skipBlockComment();
            } else {
                return;
            }
        }
    }

    void skipBlockComment()
    {
        int const startLine = line_;
        position_ += 2;
        while (position_ < text_.size()) {
            if (startsWith("*/")) {
                position_ += 2;
                return;
            }
            if (text_[position_] == '\n') {
                ++line_;
            }
            ++position_;
        }
        throw InputError(displayName_ + ": unterminated comment started at line " +
                         std::to_string(startLine) + "; a '/*' comment must end with '*/'");
    }

    LexToken next()
    {
        char const c = text_[position_];
        switch (c) {
        case '{': return punctuation(LexToken::Kind::openBrace);
        case '}': return punctuation(LexToken::Kind::closeBrace);
        case '(': return punctuation(LexToken::Kind::openParen);
        case ')': return punctuation(LexToken::Kind::closeParen);
        case ';': return punctuation(LexToken::Kind::semicolon);
        case '"': return quotedString();
        default: return word();
        }
    }

    LexToken punctuation(LexToken::Kind kind)
    {
        LexToken token{kind, std::string(1, text_[position_]), line_, line_};
        ++position_;
        return token;
    }

    LexToken quotedString()
    {
        int const startLine = line_;
        ++position_;
        std::string content;
        while (position_ < text_.size()) {
            char const c = text_[position_];
            if (c == '"') {
                ++position_;
                return {LexToken::Kind::string, content, startLine, line_};
            }
            if (c == '\\' && position_ + 1 < text_.size() &&
                (text_[position_ + 1] == '"' || text_[position_ + 1] == '\\')) {
                content += text_[position_ + 1];
                position_ += 2;
                continue;
            }
            if (c == '\n') {
                ++line_;
            }
            content += c;
            ++position_;
        }
        throw InputError(displayName_ + ":" + std::to_string(startLine) +
                         ": unterminated string: the '\"' opened here is never closed");
    }

    LexToken word()
    {
        std::size_t const start = position_;
        while (position_ < text_.size() && !isWordDelimiter(text_[position_]) &&
               !startsWith("//") && !startsWith("/*")) {
            ++position_;
        }
        return {LexToken::Kind::word, std::string(text_.substr(start, position_ - start)), line_,
                line_};
    }

    std::string_view text_;
    std::string const& displayName_;
    std::size_t position_ = 0;
    int line_ = 1;
};

}  // namespace

std::string oneLine(std::string message)
{
    std::string out;
    out.reserve(message.size());
    for (char c : message) {
        if (c == '\n') {
            out += "\\n";
        } else if (c == '\r') {
            out += "\\r";
        } else {
            out += c;
        }
    }
    return out;
}

bool isValidUtf8(std::string_view text)
{
    for (std::size_t i = 0; i < text.size();) {
        if (static_cast<unsigned char>(text[i]) < 0x80) {
            ++i;
        } else if (std::size_t const length = utf8SequenceLength(text, i)) {
            i += length;
        } else {
            return false;
        }
    }
    return true;
}

bool isWordDelimiter(char c)
{
    auto const byte = static_cast<unsigned char>(c);
    return byte <= 0x20 || byte == 0x7F || c == ';' || c == '{' || c == '}' || c == '(' ||
           c == ')' || c == '"';
}

std::vector<LexToken> tokenize(std::string_view text, std::string const& displayName)
{
    checkIsText(text, displayName);
    return Lexer(text, displayName).run();
}

}  // namespace dem::caseio::detail
