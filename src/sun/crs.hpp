// The CRS room: a Georef's CRS as a PROJ object, located on its own ellipsoid.
//
// A CRS is built from the GeoKeys' EPSG codes through PROJ's database, or, for user-defined
// GeoKeys, from libgeotiff's translation of its GTIFDefn into a PROJ definition; a compound
// CRS contributes its horizontal part (and the unit of its vertical part). Any CRS that PROJ
// can transform to its own geographic CRS is located.
//
// Conventions: CRS coordinates (x, y) are the geotransform's, in the file's units and in
// GDAL's traditional GIS order (easting, northing / longitude, latitude) whatever the axis
// order of the EPSG definition. Latitudes and longitudes are geodetic degrees on the CRS's own
// datum (no datum shift), longitudes from Greenwich. gamma is the meridian convergence as
// GeographicLib's GeoConvert and PROJ's `proj -V` give it: the angle from grid north to the
// image of the meridian in the grid, positive when grid north is clockwise from true north.
// Failures are values (LocatedCrs::crs empty), not exceptions, so that ground_pixel_size can
// fall back to the geotransform.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "hillshadow/raster.hpp"

namespace hillshadow::sun {

struct CrsPoint {
    double lat_deg = 0;
    double lon_deg = 0;
    double convergence_deg = 0;
    bool valid = false;  ///< false outside the projection's domain (or a non-finite result)
};

class ProjCrs;

/// A located CRS. Safe to use from several threads (calls are serialised).
class Crs {
public:
    explicit Crs(std::unique_ptr<ProjCrs> impl);
    ~Crs();
    Crs(const Crs&) = delete;
    Crs& operator=(const Crs&) = delete;

    /// Inverse projection of (x, y), in the file's units, with the convergence there.
    CrsPoint to_geographic(double x, double y) const;

    /// Whether (x, y) (file units) comes back from the round trip through geographic
    /// coordinates within `tolerance` (file units), at a latitude within +-90 degrees. PROJ's
    /// inverse answers for some points outside a projection's domain (a UTM northing of -1e8 m
    /// reads as 0.3 N 93 E); the forward projection of that answer does not return to them.
    bool round_trips(double x, double y, double tolerance) const;

    /// The ellipsoid the latitudes/longitudes refer to (for geodesics) and PROJ's name of it.
    const Ellipsoid& ellipsoid() const;
    const std::string& ellipsoid_name() const;
    /// e.g. "EPSG:3035 (ETRS89-extended / LAEA Europe on GRS 1980)".
    const std::string& description() const;

    /// Whether the two CRSs are the same for PROJ (proj_is_equivalent_to, PJ_COMP_EQUIVALENT),
    /// units of the file's coordinates included.
    bool equivalent_to(const Crs& other) const;

private:
    std::unique_ptr<ProjCrs> impl_;
};

/// A unit of the file's coordinates or heights.
struct Unit {
    std::string name;          ///< "metre", "US survey foot", "degree", ...
    double si = 1.0;           ///< metres (linear) or radians (angular) per unit
    bool angular = false;
};

/// The outcome of locating a Georef's CRS: the model, or why there is none.
struct LocatedCrs {
    std::shared_ptr<const Crs> crs;  ///< empty when the CRS cannot be located
    bool has_crs = false;            ///< the Georef declares some CRS (located or not)
    std::string name;                ///< "EPSG:n", "EPSG:h+v", the citation, or "user-defined"/"none"
    std::string why_not;             ///< reason, when `crs` is empty
    std::optional<Unit> horizontal;  ///< the geotransform's unit, when known
    std::optional<Unit> vertical;    ///< the heights' unit, when the file declares one
};

/// Reads the CRS from the GeoKeys in georef.tags (Georef's interpreted fields fill gaps, so a
/// Georef built without tags works too). Results are cached: locating is cheap after the first.
LocatedCrs locate_crs(const Georef& georef);

/// What the GeoKeys say about the ellipsoid and the projected linear unit, with libgeotiff's
/// GTIFGetDefn and PROJ's database (for the Georef's interpreted fields).
struct DeclaredDatum {
    std::optional<Ellipsoid> ellipsoid;
    std::optional<double> linear_unit_m;  ///< of a projected CRS
};
DeclaredDatum declared_datum(const GeoTiffTags& tags);

}  // namespace hillshadow::sun
