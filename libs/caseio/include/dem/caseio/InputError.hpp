#pragma once
/// \file InputError.hpp
/// Bad input: a dictionary, a VTK file, a command line or a case layout that cannot be used.
/// The message is complete and user-facing ("constant/gravity:3: expected a number for 'g', found
/// 'abc'"); applications print it on one line and exit non-zero.

#include <stdexcept>
#include <string>

namespace dem::caseio {

class InputError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

}  // namespace dem::caseio
