// Helpers comparing every backend against the reference ray cast.
#pragma once

#include <gtest/gtest.h>

#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

#include "hillshadow/error.hpp"
#include "hillshadow/shadow.hpp"

namespace hillshadow::test {

/// Number of pixels where two masks differ (and a description of the first few).
inline std::size_t count_mismatches(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b,
                                    int width, std::string* where = nullptr) {
    std::size_t n = 0;
    std::ostringstream os;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (a[i] != b[i]) {
            if (n < 5) os << " (x=" << i % width << ", y=" << i / width << ": " << int(a[i]) << " vs " << int(b[i]) << ")";
            ++n;
        }
    if (where) *where = os.str();
    return n;
}

inline std::vector<double> test_azimuths() {
    std::vector<double> az;
    for (int k = 0; k < 24; ++k) az.push_back(15.0 * k + (k % 3 == 1 ? 0.37 : 0.0));
    return az;
}

inline const std::vector<double>& test_altitudes() {
    static const std::vector<double> alt = {2, 5, 15, 30, 60};
    return alt;
}

/// Every backend of shadow_mask against Backend::Brute for one light; 0 mismatches expected.
inline void expect_backends_match(const std::vector<float>& h, int width, int height, const LightParams& lp,
                                  const std::string& label) {
    const CanonicalLight light = canonical_light(lp);
    ShadowOptions brute;
    brute.backend = Backend::Brute;
    const auto reference = shadow_mask(h, width, height, light, brute);
    for (Backend b : {Backend::SMap, Backend::SMapPaper}) {
        ShadowOptions o;
        o.backend = b;
        std::string where;
        const std::size_t n = count_mismatches(shadow_mask(h, width, height, light, o), reference, width, &where);
        EXPECT_EQ(n, 0u) << label << " az=" << lp.azimuth_deg << " alt=" << lp.altitude_deg
                         << (b == Backend::SMap ? " smap" : " smap-paper") << where;
    }
}

}  // namespace hillshadow::test
