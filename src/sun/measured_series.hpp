// What the measured series share (a --dni series, irradiance.hpp; a --irradiance series,
// diffuse.hpp): their rows' fields and the lookup of an instant among their times.
#pragma once

#include <string>
#include <vector>

namespace hillshadow::sun {

/// The text without leading and trailing blanks (spaces, tabs, a CR).
std::string trim_field(const std::string& s);

/// "2026-06-21T10:00:00+00:00": an instant as the series' messages name it.
std::string series_time(double unix_seconds);

/// The index i of the first time >= t (times increasing); t equals times[i] or lies between
/// times[i - 1] and times[i]. @exception Error "NAME: no WHAT at T (the series covers A .. B)"
/// for a t outside the series.
std::size_t series_index(const std::vector<double>& times, double t, const std::string& name, const char* what);

}  // namespace hillshadow::sun
