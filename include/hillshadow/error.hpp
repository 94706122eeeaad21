// hillshadow — error model.
//
// Conventions for the whole public API (stated once, here):
//  * Every function reports failure by throwing; nothing returns an error code.
//  * hillshadow::Error: bad input data or a runtime failure (missing file, not a raster,
//    unwritable directory, ...). The message is one line, meant for the user, and names
//    the file or option concerned. The command line maps it to exit status 1.
//  * hillshadow::UsageError: an option value or combination the user must change
//    (e.g. --pixel-size on a georeferenced input). The command line maps it to exit status 2.
#pragma once

#include <stdexcept>
#include <string>

namespace hillshadow {

class Error : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

class UsageError : public Error {
public:
    using Error::Error;
};

}  // namespace hillshadow
