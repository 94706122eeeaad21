// Tests that use an external program as an oracle (gdalinfo, gdaldem, GeoConvert, proj, ...)
// skip without it, unless HILLSHADOW_REQUIRE_TOOLS=1 (scripts/test.sh, what CI runs), when they
// fail instead: scripts/install-deps.sh installs every such program, so a missing one is a
// broken machine, not a reason to test less. The skips that stay skips by design are those of
// tests that need the shared DEM folder when it is absent, and of inputs gdaldem cannot read (EXR).
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>

namespace hillshadow::test {

inline bool tools_required() {
    const char* v = std::getenv("HILLSHADOW_REQUIRE_TOOLS");
    return v && std::strcmp(v, "1") == 0;
}

/// Skips (or fails, when required) the current test unless `have` is true; `what` names the
/// missing program(s).
#define HILLSHADOW_NEED_TOOLS(have, what)                                                            \
    do {                                                                                             \
        if (!(have)) {                                                                               \
            if (::hillshadow::test::tools_required())                                                \
                FAIL() << what << " not installed, and HILLSHADOW_REQUIRE_TOOLS=1 requires it"       \
                       << " (scripts/install-deps.sh installs it)";                                  \
            GTEST_SKIP() << what << " not installed (HILLSHADOW_REQUIRE_TOOLS=1 fails)";             \
        }                                                                                            \
    } while (0)

}  // namespace hillshadow::test
