// libFuzzer target: any bytes as a dictionary file. Bad input must end in caseio::InputError
// (exit 1 with one line, in an application); any other exception, a crash or a sanitizer report
// is a finding. A parsed dictionary is also read through the accessors the applications use.

#include "dem/caseio/Dictionary.hpp"
#include "dem/caseio/InputError.hpp"

#include <cstddef>
#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(std::uint8_t const* data, std::size_t size) {
    std::string_view const text(reinterpret_cast<char const*>(data), size);
    try {
        auto const d = dem::caseio::Dictionary::parse(text, "system/fuzzDict");
        for (auto const& key : d.keys()) {
            try { (void)d.scalar(key); } catch (dem::caseio::InputError const&) {}
            try { (void)d.integer(key); } catch (dem::caseio::InputError const&) {}
            try { (void)d.boolean(key); } catch (dem::caseio::InputError const&) {}
            try { (void)d.word(key); } catch (dem::caseio::InputError const&) {}
            try { (void)d.scalarList(key); } catch (dem::caseio::InputError const&) {}
            try { (void)d.choice(key, {"none", "richefeu"}); } catch (dem::caseio::InputError const&) {}
            (void)d.lineOf(key);
            (void)d.isSubDict(key);
        }
    } catch (dem::caseio::InputError const&) {
    }
    return 0;
}
