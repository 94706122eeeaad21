// Loading the OpenImageIO module (see oiio_module_api.hpp) on first use.
//
// Where it is looked for: the file named by the environment variable HILLSHADOW_OIIO_MODULE
// when set; else hillshadow_oiio.so in the running executable's directory (the build puts it
// next to the hillshadow binary); else, for programs inside the build tree (the tests, the
// benchmarks), the build's own module; else the install directory, <libdir>/hillshadow/.
#pragma once

#include <string>

#include "io/oiio_module_api.hpp"

namespace hillshadow::io {

/// The module's function table. @param action  "cannot read <path>" or "cannot write <path>":
/// the start of the message when the module cannot be loaded.
/// @exception Error  "<action>: the OpenImageIO module (hillshadow_oiio.so) could not be
///                   loaded: <dlerror()'s reason>"
const OiioModule& oiio_module(const std::string& action);

}  // namespace hillshadow::io
