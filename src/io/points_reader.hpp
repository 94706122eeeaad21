// Helpers shared by the CSV and GeoJSON point readers (include/hillshadow/points_io.hpp).
#pragma once

#include <optional>
#include <string>

#include "hillshadow/points_io.hpp"

namespace hillshadow::io {

std::string lower(std::string s);

/// The whole text as a finite number (surrounding blanks allowed); nullopt otherwise.
std::optional<double> parse_number(const std::string& text);

/// The checks every record passes (latitude range, height >= 0). @exception Error "name:line: ..."
void check_record(const PointRecord& r, PointCoordinates coordinates, const std::string& name);

}  // namespace hillshadow::io
