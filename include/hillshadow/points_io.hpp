// hillshadow — reading query points: a CSV of x,y (the DEM's CRS) or lon,lat columns, or a
// GeoJSON FeatureCollection of Point features.
//
// Conventions:
//  * CSV: a header row, then one point a row; comma-separated, fields may be double-quoted
//    ("" is a quote inside one); blank lines are skipped; a UTF-8 byte order mark and CR line
//    ends are accepted. Columns are recognised case-insensitively: x and y, or lon and lat (the
//    two pairs exclude each other), id and height_above_ground optional; others are ignored.
//  * GeoJSON: a FeatureCollection (or one Feature) of Point geometries, coordinates lon,lat
//    (RFC 7946; a third coordinate is ignored). A legacy top-level "crs" member that names a
//    CRS other than OGC CRS84 / EPSG:4326 means the coordinates are x,y in the DEM's CRS. id is
//    the feature's id, else properties.id; height_above_ground is properties.height_above_ground
//    (property names case-insensitive; null or missing: not given).
//  * A point without an id is given its 1-based position in the file.
//  * Errors: hillshadow::Error, one line "<file>:<line>: <reason>" for a bad row or feature (a
//    missing or non-numeric coordinate, a latitude beyond +-90, a negative or non-finite height).
#pragma once

#include <istream>
#include <optional>
#include <string>
#include <vector>

namespace hillshadow {

enum class PointCoordinates {
    Crs,     ///< x,y in the DEM's CRS (its geotransform's units)
    LonLat,  ///< geodetic longitude, latitude in degrees
};

struct PointRecord {
    std::string id;
    double a = 0, b = 0;                        ///< x,y or lon,lat
    std::optional<double> height_above_ground;  ///< >= 0 when given
    int line = 0;                               ///< 1-based line of the file it came from
};

struct PointFile {
    PointCoordinates coordinates = PointCoordinates::Crs;
    std::vector<PointRecord> points;
};

/// Reads a CSV of points; `name` is used in messages. @exception Error
PointFile read_points_csv(std::istream& in, const std::string& name);

/// Parses a GeoJSON text of points; `name` is used in messages. @exception Error
PointFile parse_points_geojson(const std::string& text, const std::string& name);

/// Reads a points file: GeoJSON when its name ends in .geojson or .json (any case) or its first
/// non-blank character is '{', else CSV. @exception Error  unreadable file, bad content.
PointFile read_points(const std::string& path);

}  // namespace hillshadow
