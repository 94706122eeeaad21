// hillshadow — where a DEM lies on the Earth: geographic position, meridian convergence and
// ground pixel size, from the file's GeoTIFF CRS (PROJ for the CRS, GeographicLib for
// geodesics).
//
// Conventions:
//  * Angles in degrees, lengths in metres. Latitudes and longitudes are geodetic, on the
//    CRS's own datum (NAD83 and ETRS89 positions are not shifted to WGS 84: the metre-level
//    difference does not matter for the sun).
//  * Pixel coordinates are continuous and GDAL's: (0, 0) is the top-left corner of the top-left
//    pixel, so (col + 0.5, row + 0.5) is the centre of pixel (col, row).
//  * The centre pixel is (floor(width / 2), floor(height / 2)); DemGeodesy::center is its centre.
//  * Meridian convergence gamma is the angle from the meridian's image in the grid to grid
//    north, clockwise: PROJ's proj_factors / `proj -V` "Convergence", and for conformal
//    projections GeographicLib's (`GeoConvert -c`'s) bearing of grid north from true north.
//    It is computed from 8th-order central differences of the projection along the meridian
//    (about 1e-13 degrees; proj -V's own derivative is good to about 1e-9). A direction with
//    true azimuth A (clockwise from true north) has grid azimuth A - gamma (clockwise from
//    grid north, i.e. from "up" in a north-up raster). Geographic and Web Mercator CRSs have
//    gamma = 0.
//  * CRSs located: any CRS that PROJ can transform to geographic coordinates. The CRS is built
//    from the GeoKeys' EPSG codes through PROJ's database (EPSG:3035, 27700, 2056, 2228, 3413,
//    5041, ...), and for user-defined GeoKeys from libgeotiff's translation of its definition
//    (GTIFGetDefn, GTIFGetProj4Defn); a compound CRS (ProjectedCSType + VerticalCSType) is
//    located through its horizontal part. Latitudes and longitudes come from PROJ's inverse
//    projection to the CRS's own geographic CRS; geodesics (GeographicLib) use its ellipsoid.
//    A geographic CRS whose ellipsoid is not given is taken to be on WGS 84.
//  * Units: the geotransform is in the file's horizontal unit (ProjLinearUnits or the CRS's,
//    e.g. US survey feet for EPSG:2228); ground pixel sizes are metres whatever it is. Heights
//    are metres unless the file says otherwise: a vertical CRS (VerticalCSTypeGeoKey, e.g.
//    EPSG:6360 NAVD88 height (ftUS)) or VerticalUnitsGeoKey gives their unit.
//  * Errors: hillshadow::Error. A CRS that cannot be located gives
//    "<reason>: cannot locate CRS '<EPSG:n or citation>' on the ellipsoid: give --lat/--lon
//    (and --convergence)"; callers prepend the file name.
#pragma once

#include <optional>
#include <string>

#include "hillshadow/raster.hpp"

namespace hillshadow {

struct GroundPixelSize {
    double x = 1.0;      ///< ground length of one pixel along a row
    double y = 1.0;      ///< ground length of one pixel along a column
    std::string source;  ///< how it was obtained, for messages
};

struct GeoPoint {
    double lat_deg = 0;
    double lon_deg = 0;
};

struct DemGeodesy {
    GeoPoint center;             ///< the centre pixel's centre
    double convergence_deg = 0;  ///< meridian convergence gamma at `center`
    GroundPixelSize pixel;       ///< as ground_pixel_size
    std::string crs_description; ///< e.g. "EPSG:3035 (ETRS89-extended / LAEA Europe on GRS 1980)"
};

/// A unit of a DEM's coordinates or heights.
struct CrsUnit {
    std::string name;     ///< "metre", "US survey foot", "foot", "degree", ...
    double si = 1.0;      ///< metres (linear) or radians (angular) per unit
    bool angular = false;
};

/// What a DEM's georeferencing declares, and whether PROJ locates it. Never throws.
struct CrsInfo {
    bool declared = false;                ///< the file declares some CRS (located or not)
    bool located = false;                 ///< PROJ transforms it to geographic coordinates
    std::string name;                     ///< "EPSG:3035", "EPSG:26911+5703", the citation, "user-defined" or "none"
    std::string description;              ///< located: as DemGeodesy::crs_description; otherwise `name`
    std::string why_not;                  ///< not located: the reason
    std::optional<CrsUnit> horizontal;    ///< the geotransform's unit, when known
    CrsUnit vertical{"metre", 1.0, false};  ///< the heights' unit: the file's, else metres
    bool vertical_declared = false;       ///< the file names the heights' unit (vertical CRS or VerticalUnitsGeoKey)
};
CrsInfo crs_info(const Georef& georef);

/// Height units per metre (1 for metres, 3.28084 for feet): the `scale` (gdaldem -s) that goes
/// with ground pixel sizes in metres.
double height_units_per_metre(const Georef& georef);

/// Height units per unit of `ground_pixel_size(dem)`: height_units_per_metre when it measures
/// ground metres or a linear CRS unit is known, else 1 (both are taken to be the same unit).
double height_units_per_pixel_unit(const Dem& dem);

/// gdaldem's -s for a DEM (height units per horizontal unit of its geotransform) as its declared
/// units imply it: metres per horizontal unit (111120 per degree, gdaldem's figure) over metres
/// per height unit. nullopt when the file declares no horizontal unit.
std::optional<double> implied_scale(const Georef& georef);

/// Why a scale given by the user contradicts the DEM's declared units, or nullopt: the scale is
/// nearer (on a log scale) to the other kind of unit's figure than to the one `implied_scale`
/// gives, e.g. -s 111120 on metres (the shading comes out flat) or -s 1 on degrees (saturated).
std::optional<std::string> scale_contradiction(const Georef& georef, double scale);

/// Whether two rasters have the same located CRS: PROJ's equivalence (proj_is_equivalent_to),
/// with the same units of coordinates and heights. nullopt when either is not located.
std::optional<bool> equivalent_crs(const Georef& a, const Georef& b);

/// Ground pixel size of a DEM with a geotransform.
///  * CRS located on the ellipsoid: geodesic distances (GeographicLib::Geodesic on the CRS's
///    ellipsoid) from the centre pixel's centre to the centres of its right-hand neighbour (x)
///    and of its lower neighbour (y), after inverse projection. Projected DEMs therefore include
///    the projection's scale (UTM: 0.9996 ... 1.001; Web Mercator: cos(latitude)). Two
///    distances within 1e-7 of each other (relative) are both their mean: a conformal
///    projection's square pixel, whose two distances differ only by the scale's change over
///    one pixel (ground_pixel.cpp).
///  * No CRS at all: |dx|, |dy| of the geotransform, source "geotransform (no CRS)".
///  * CRS that cannot be located: |dx|, |dy| in the CRS's units, and `source` says so.
/// @exception Error when the DEM has no geotransform (and only then).
GroundPixelSize ground_pixel_size(const Dem& dem);

/// Refuses georeferencing that cannot be on the Earth. With a located CRS, the centres of the
/// DEM's corner, edge-middle and centre pixels must survive PROJ's round trip (grid -> latitude
/// and longitude -> grid) within 1e-3 pixel, at latitudes within +-90 degrees: a UTM northing of
/// -1e8 m, which PROJ's inverse alone reads as 0.3 N 93 E, fails. A DEM without geotransform, or
/// without a CRS that PROJ locates, passes: nothing is known of where it lies.
/// @exception Error  "PATH: pixel (COL, ROW) at (X, Y) cannot be on the Earth in CRS ...".
void check_on_earth(const Dem& dem, const std::string& path);

/// Centre position, convergence, ground pixel size and CRS description of a DEM.
/// @exception Error  no geotransform; no CRS or a CRS that cannot be located (see above).
DemGeodesy dem_geodesy(const Dem& dem);

/// Geodetic latitude/longitude of a point given in pixel coordinates (see the conventions).
/// @exception Error  as dem_geodesy, or a point outside the projection's domain.
GeoPoint pixel_to_geographic(const Dem& dem, double col, double row);

/// Grid azimuth (clockwise from grid north, degrees in [0, 360)) of a direction whose true
/// azimuth is `true_azimuth_deg`, where `convergence_deg` is gamma: grid = true - gamma.
double grid_azimuth_from_true(double true_azimuth_deg, double convergence_deg);

}  // namespace hillshadow
