// A small CRS model: enough of a GeoTIFF CRS to take a point of the DEM's grid to geodetic
// latitude/longitude and meridian convergence, through GeographicLib.
//
// Conventions: CRS coordinates (x, y) are in the CRS's own units, the geotransform's (degrees
// or the angular unit for geographic CRSs, ProjLinearUnits for projected ones). Angles are in
// degrees; gamma is GeographicLib's meridian convergence (bearing of grid north from true
// north, clockwise). Failures are values (LocatedCrs::crs empty), not exceptions, so that
// ground_pixel_size can fall back to the geotransform.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <utility>

#include "hillshadow/raster.hpp"

namespace hillshadow::sun {

struct CrsPoint {
    double lat_deg = 0;
    double lon_deg = 0;
    double convergence_deg = 0;
    bool valid = false;  ///< false outside the projection's domain (or a non-finite result)
};

class Crs {
public:
    Crs(Ellipsoid ellipsoid, std::string description)
        : ellipsoid_(ellipsoid), description_(std::move(description)) {}
    virtual ~Crs() = default;
    Crs(const Crs&) = delete;
    Crs& operator=(const Crs&) = delete;

    /// Inverse projection of (x, y), in the CRS's units.
    virtual CrsPoint to_geographic(double x, double y) const = 0;

    /// The ellipsoid the latitudes/longitudes refer to (for geodesics).
    const Ellipsoid& ellipsoid() const { return ellipsoid_; }
    const std::string& description() const { return description_; }

private:
    Ellipsoid ellipsoid_;
    std::string description_;
};

/// The outcome of locating a Georef's CRS: the model, or why there is none.
struct LocatedCrs {
    std::unique_ptr<const Crs> crs;  ///< empty when the CRS cannot be located
    bool has_crs = false;            ///< the Georef declares some CRS (located or not)
    std::string name;                ///< "EPSG:n", the citation, or "user-defined"/"none"
    std::string why_not;             ///< reason, when `crs` is empty
};

/// Reads the CRS from the GeoKeys in georef.tags (Georef's interpreted fields fill gaps, so a
/// Georef built without tags works too).
LocatedCrs locate_crs(const Georef& georef);

// ---- Projections (crs.cpp) -------------------------------------------------------------------

/// Human name of an ellipsoid ("WGS 84", "GRS 1980", or its a and 1/f).
std::string ellipsoid_name(const Ellipsoid& e);

/// Geographic CRS; `unit_deg` degrees per coordinate unit, `prime_meridian_deg` east of Greenwich.
std::unique_ptr<const Crs> make_geographic(const Ellipsoid& e, double unit_deg,
                                           double prime_meridian_deg, std::string description);

/// EPSG:3857: spherical Mercator on a = 6378137 m; latitudes are read as WGS 84 ones.
std::unique_ptr<const Crs> make_web_mercator(std::string description);

/// Parameters shared by the projected CRSs: angles in degrees, false easting/northing in
/// metres, `unit_m` metres per CRS unit.
struct ProjectionParams {
    double lat0 = 0;   ///< latitude of the (natural or false) origin
    double lon0 = 0;   ///< longitude of the origin / central meridian
    double k0 = 1;     ///< scale at the natural origin (TM, LCC 1SP, PS variant A)
    double false_easting = 0;
    double false_northing = 0;
    double unit_m = 1;
};

/// Transverse Mercator (GeographicLib's Krüger series, as used for UTM).
std::unique_ptr<const Crs> make_transverse_mercator(const Ellipsoid& e, const ProjectionParams& p,
                                                    std::string description);

/// UTM zone 1..60 on ellipsoid `e` (k0 0.9996, false easting 500 km, false northing 10000 km
/// in the south): the same formulas as GeographicLib::UTMUPS on WGS 84.
std::unique_ptr<const Crs> make_utm(const Ellipsoid& e, int zone, bool north, double unit_m,
                                    std::string description);

/// UPS (k0 0.994, false easting and northing 2000 km), as GeographicLib::UTMUPS.
std::unique_ptr<const Crs> make_ups(const Ellipsoid& e, bool north, double unit_m,
                                    std::string description);

/// Lambert Conformal Conic with one standard parallel (p.lat0, scale p.k0 there).
std::unique_ptr<const Crs> make_lcc_1sp(const Ellipsoid& e, const ProjectionParams& p,
                                        std::string description);

/// Lambert Conformal Conic with two standard parallels; p.lat0/p.lon0 is the false origin and
/// p.false_easting/northing its coordinates.
std::unique_ptr<const Crs> make_lcc_2sp(const Ellipsoid& e, double stdlat1, double stdlat2,
                                        const ProjectionParams& p, std::string description);

/// Polar Stereographic about the pole of `north`; p.lon0 is the meridian "straight down" (north)
/// or "straight up" (south). Scale p.k0 at the pole (variant A) when `true_scale_lat` is absent,
/// otherwise scale p.k0 on the latitude of true scale (variant B).
std::unique_ptr<const Crs> make_polar_stereographic(const Ellipsoid& e, bool north,
                                                    const std::optional<double>& true_scale_lat,
                                                    const ProjectionParams& p,
                                                    std::string description);

}  // namespace hillshadow::sun
