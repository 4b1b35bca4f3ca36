#pragma once
/// \file DictionaryText.hpp
/// One dictionary file as its text, edited entry by entry while everything else stays as the
/// user wrote it: comments, blank lines, alignment, the order of the entries (caseDict,
/// parameterStudy; docs/user/caseDict.md).
///
///     DictionaryText text = DictionaryText::read(caseDir / "constant/capillaryProperties",
///                                                "constant/capillaryProperties");
///     text.set("roughness", "1e-4");      // replaces the value in place, or adds the entry
///     text.remove("lambdaFactor");
///     writeFileAtomically(file, text.text());
///
/// An entry is named by its path: "endTime" at the top, "compaction/walls" inside a
/// sub-dictionary. The FoamFile header is not an entry. Every edit is checked: a value that is
/// not one well-formed dictionary value ("1;", "(1 2", "{") is an InputError, and the edited text
/// always parses (Dictionary::parse) with the same entries as before but the one edited.

#include "dem/caseio/Dictionary.hpp"

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace dem::caseio {

class DictionaryText {
public:
    /// `text` as a dictionary that messages call `displayName`; InputError when it does not parse.
    DictionaryText(std::string text, std::string displayName);

    /// The file's text; InputError when it cannot be read or does not parse.
    static DictionaryText read(std::filesystem::path const& file, std::string displayName);

    std::string const& text() const { return text_; }
    std::string const& name() const { return name_; }

    /// The text parsed.
    Dictionary dictionary() const { return Dictionary::parse(text_, name_); }

    /// True if `path` names an entry (a value or a sub-dictionary).
    bool found(std::string_view path) const;

    /// True if `path` names a sub-dictionary.
    bool isSubDict(std::string_view path) const;

    /// The value of entry `path` as the file writes it (tokens, spaces and line breaks between
    /// them as they are); for a sub-dictionary, its text between the braces. InputError when
    /// there is no such entry.
    std::string value(std::string_view path) const;

    /// The line of entry `path`; InputError when there is none.
    int lineOf(std::string_view path) const;

    /// The keywords of the sub-dictionary `scope` ("" for the top), in file order.
    std::vector<std::string> keywords(std::string_view scope = "") const;

    /// Gives entry `path` the value `value` (one dictionary value: "1e-4", "(0 0 -9.81)",
    /// "\"a b\"", "yes"): in place when it exists, keeping the space before it and whatever
    /// follows its ';'; otherwise added after the last entry of its sub-dictionary, indented and
    /// aligned like that entry. The sub-dictionary must exist. InputError for a malformed value
    /// or when `path` is a sub-dictionary.
    void set(std::string_view path, std::string_view value);

    /// set() for an entry that must not exist yet (InputError if it does).
    void add(std::string_view path, std::string_view value);

    /// Removes entry `path` (a value or a whole sub-dictionary) with the comment that follows it
    /// on its line, and its line when nothing else is left on it. InputError if it is absent.
    void remove(std::string_view path);

    /// Where one entry sits in the text (byte offsets).
    struct Span {
        std::string path;         ///< "compaction/walls"
        std::string keyword;      ///< "walls"
        std::string scope;        ///< "compaction"
        int line = 0;             ///< of the keyword
        bool subDictionary = false;
        std::size_t begin = 0;       ///< the keyword's first character
        std::size_t valueBegin = 0;  ///< the value's first character (a sub-dictionary: after '{')
        std::size_t valueEnd = 0;    ///< just past the value's last character (a sub-dictionary: at '}')
        std::size_t end = 0;         ///< just past the ';' (a sub-dictionary: past '}' and its optional ';')
    };

    /// Every entry, sub-dictionaries' entries included, in file order.
    std::vector<Span> const& spans() const { return spans_; }

private:
    void scan();
    Span const* find(std::string_view path) const;
    Span const& require(std::string_view path) const;
    /// Replaces the text, checking that it still parses; the spans are found again.
    void replaceText(std::string text, std::string const& what);
    static std::string checkedValue(std::string_view value, std::string_view path, std::string const& name);

    std::string text_;
    std::string name_;
    std::vector<Span> spans_;
};

}  // namespace dem::caseio
