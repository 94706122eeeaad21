// Periodic-term tables of the NREL Solar Position Algorithm.
//
// Source: I. Reda and A. Andreas, "Solar position algorithm for solar radiation applications",
// Solar Energy 76(5), 577-589 (2004); NREL/TP-560-34302, revised January 2008.
//  * Table A4.2: Earth periodic terms (VSOP87, as abridged by Meeus) for the heliocentric
//    longitude L0..L5, latitude B0..B1 and radius vector R0..R4. Each term contributes
//    A * cos(B + C * JME); A in units of 1e-8 rad (1e-8 AU for R), B in rad, C in rad per
//    Julian ephemeris millennium.
//  * Table A4.3: the 63 periodic terms of the nutation in longitude and obliquity (IAU 1980):
//    multipliers Y0..Y4 of the arguments X0..X4, and coefficients a, b (longitude) and c, d
//    (obliquity) in units of 0.0001 arcsecond (b and d per Julian century).
#pragma once

#include <array>
#include <span>

namespace hillshadow::spa {

struct PeriodicTerm {
    double a;  ///< amplitude
    double b;  ///< phase, rad
    double c;  ///< frequency, rad per Julian ephemeris millennium
};

/// Series L0..L5, B0..B1, R0..R4: the value is sum_i (sum of series i) * JME^i.
extern const std::array<std::span<const PeriodicTerm>, 6> kEarthLongitudeSeries;
extern const std::array<std::span<const PeriodicTerm>, 2> kEarthLatitudeSeries;
extern const std::array<std::span<const PeriodicTerm>, 5> kEarthRadiusSeries;

struct NutationTerm {
    std::array<int, 5> y;  ///< multipliers of X0 (D), X1 (M), X2 (M'), X3 (F), X4 (Omega)
    double a, b;           ///< longitude: (a + b * JCE) * sin(argument)
    double c, d;           ///< obliquity: (c + d * JCE) * cos(argument)
};

extern const std::array<NutationTerm, 63> kNutationTerms;

}  // namespace hillshadow::spa
