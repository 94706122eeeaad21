// The CRS model against independent oracles: GeographicLib's GeoConvert for UTM/UPS (positions
// and `GeoConvert -c` convergence), PROJ (gdaltransform, `proj -V`) for the other projections,
// and the GeoKey directory reader on hand-made directories.
#include <GeographicLib/UTMUPS.hpp>

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "hillshadow/error.hpp"
#include "hillshadow/geodesy.hpp"
#include "sun/geokeys.hpp"
#include "unit/test_geodesy_support.hpp"

namespace hillshadow {
namespace {

using test::error_of;
using test::fmt;
using test::KeyBuilder;
using test::MaxError;
using namespace hillshadow::sun;

constexpr double kPositionTolerance = 1e-9;     // degrees; the brief's bound is 1e-6
constexpr double kConvergenceTolerance = 1e-8;  // degrees; GeoConvert -c -p 8 prints 13 decimals

// ---- GeoKey directory -----------------------------------------------------------------------

TEST(GeodesyGeoKeys, ReadsShortDoubleAndAsciiKeys) {
    const GeoTiffTags tags =
        KeyBuilder().code(1024, 1).number(3080, -33.5).text(1026, "My CRS").code(3072, 32767).tags();
    const GeoKeys keys(tags);
    EXPECT_EQ(keys.code(kGTModelType), 1);
    EXPECT_EQ(keys.code(kProjectedCSType), 32767);
    EXPECT_EQ(keys.number(kProjNatOriginLong), -33.5);
    EXPECT_EQ(keys.number(kGTModelType), 1.0);  // a SHORT reads as a number too
    EXPECT_EQ(keys.text(kGTCitation), "My CRS");
    EXPECT_FALSE(keys.code(kProjNatOriginLong));  // a DOUBLE key is no SHORT
    EXPECT_FALSE(keys.text(kGTModelType));
    EXPECT_FALSE(keys.number(kProjFalseEasting));
    EXPECT_EQ(keys.first_number({kProjFalseEasting, kProjNatOriginLong}), -33.5);
}

TEST(GeodesyGeoKeys, MalformedEntriesReadAsAbsent) {
    GeoTiffTags tags = KeyBuilder().code(1024, 1).number(3082, 5.0).text(1026, "x").tags();
    tags.double_params.clear();  // the DOUBLE key now points past the end
    tags.ascii_params.clear();
    tags.key_directory[3] = 50;  // more keys announced than stored
    const GeoKeys keys(tags);
    EXPECT_EQ(keys.code(kGTModelType), 1);
    EXPECT_FALSE(keys.number(kProjFalseEasting));
    EXPECT_FALSE(keys.text(kGTCitation));
    EXPECT_TRUE(GeoKeys(GeoTiffTags{}).empty());
}

// ---- UTM and UPS against GeoConvert ---------------------------------------------------------

struct GridCase {
    int epsg;
    std::string zone;  // GeoConvert's designation: "31n", or "n"/"s" for UPS
    double easting, northing;
};

// Both hemispheres, the antimeridian zones, and points 2.7 to 6.5 degrees of longitude from the
// central meridian at mid and high latitudes (beyond the zone edge).
const GridCase kGridCases[] = {
    {32631, "31n", 800000, 5000000},  {32631, "31n", 500000, 4000000}, {32611, "11n", 390000, 3817500},
    {32601, "1n", 200000, 7000000},   {32660, "60n", 780000, 6600000}, {32633, "33n", 920000, 5600000},
    {32733, "33s", 250000, 6000000},  {32760, "60s", 700000, 4500000}, {32725, "25s", 293770, 9115766},
    {32719, "19s", 150000, 3900000},  {32661, "n", 2500000, 1500000},  {32661, "n", 1700000, 2600000},
    {32761, "s", 1500000, 2800000},   {32761, "s", 2300000, 1900000},
};

std::string geoconvert_zone_option(const std::string& zone) { return zone.size() == 1 ? "0" : zone; }

TEST(GeodesyUtmUps, PositionAndConvergenceMatchGeoConvert) {
    HILLSHADOW_NEED_TOOLS(test::have_program("GeoConvert"), "GeoConvert");
    MaxError position("UTM/UPS centre vs GeoConvert (deg)"), convergence("UTM/UPS gamma vs GeoConvert -c (deg)");
    for (const GridCase& c : kGridCases) {
        const std::string input = c.zone + " " + fmt(c.easting) + " " + fmt(c.northing) + "\\n";
        const auto ll = test::pipe_numbers(input, "GeoConvert -g -p 9");
        const auto gk = test::pipe_numbers(input, "GeoConvert -c -p 8 -z " + geoconvert_zone_option(c.zone));
        ASSERT_EQ(ll.size(), 2u) << c.epsg;
        ASSERT_EQ(gk.size(), 2u) << c.epsg;
        const DemGeodesy g = dem_geodesy(test::dem_around(test::epsg_projected_keys(c.epsg), c.easting,
                                                          c.northing, 30, 30));
        position.add(g.center.lat_deg - ll[0]);
        position.add(test::lon_diff(g.center.lon_deg, ll[1]));
        convergence.add(g.convergence_deg - gk[0]);
        EXPECT_NEAR(g.center.lat_deg, ll[0], kPositionTolerance) << c.epsg << " " << c.zone;
        EXPECT_NEAR(test::lon_diff(g.center.lon_deg, ll[1]), 0.0, kPositionTolerance) << c.epsg;
        EXPECT_NEAR(g.convergence_deg, gk[0], kConvergenceTolerance) << c.epsg << " " << c.zone;
    }
    EXPECT_GT(convergence.value(), 0.0);  // the record line is meaningful
}

TEST(GeodesyUtmUps, SameAsGeographicLibUtmups) {
    for (const GridCase& c : kGridCases) {
        int zone = 0;
        bool north = false;
        GeographicLib::UTMUPS::DecodeEPSG(c.epsg, zone, north);
        double lat = 0, lon = 0, gamma = 0, k = 0;
        GeographicLib::UTMUPS::Reverse(zone, north, c.easting, c.northing, lat, lon, gamma, k);
        const DemGeodesy g = dem_geodesy(test::dem_around(test::epsg_projected_keys(c.epsg), c.easting,
                                                          c.northing, 30, 30));
        EXPECT_NEAR(g.center.lat_deg, lat, 1e-12) << c.epsg;
        EXPECT_NEAR(test::lon_diff(g.center.lon_deg, lon), 0.0, 1e-12) << c.epsg;
        EXPECT_NEAR(g.convergence_deg, gamma, 1e-12) << c.epsg;
        // The ground pixel includes the grid scale k (0.9996 on the central meridian).
        EXPECT_NEAR(g.pixel.x, 30.0 / k, 30.0 * 2e-5) << c.epsg;
        EXPECT_NEAR(g.pixel.y, 30.0 / k, 30.0 * 2e-5) << c.epsg;
    }
}

TEST(GeodesyUtmUps, Grs80ZonesAreWithinMicrodegreesOfWgs84) {
    HILLSHADOW_NEED_TOOLS(test::have_program("GeoConvert"), "GeoConvert");
    // ETRS89 33N, NAD83 11N, SIRGAS 2000 25S: GRS 80 differs from WGS 84 by 0.1 mm in b.
    const GridCase cases[] = {{25833, "33n", 400000, 5800000}, {26911, "11n", 390000, 3817500},
                              {31985, "25s", 293770, 9115766}};
    MaxError position("GRS80 UTM centre vs GeoConvert (WGS84) (deg)");
    for (const GridCase& c : cases) {
        const std::string input = c.zone + " " + fmt(c.easting) + " " + fmt(c.northing) + "\\n";
        const auto ll = test::pipe_numbers(input, "GeoConvert -g -p 9");
        const auto gk = test::pipe_numbers(input, "GeoConvert -c -p 8 -z " + c.zone);
        ASSERT_EQ(ll.size(), 2u);
        ASSERT_EQ(gk.size(), 2u);
        const DemGeodesy g = dem_geodesy(test::dem_around(test::epsg_projected_keys(c.epsg), c.easting,
                                                          c.northing, 30, 30));
        position.add(g.center.lat_deg - ll[0]);
        EXPECT_NEAR(g.center.lat_deg, ll[0], 1e-8) << c.epsg;
        EXPECT_NEAR(test::lon_diff(g.center.lon_deg, ll[1]), 0.0, 1e-8) << c.epsg;
        EXPECT_NEAR(g.convergence_deg, gk[0], 1e-8) << c.epsg;
        EXPECT_NE(g.crs_description.find("GRS 1980"), std::string::npos) << g.crs_description;
    }
}

TEST(GeodesyUtmUps, UserDefinedUtmByProjectionCode) {
    // As olinda_dem_utm25s.tif: ProjectedCSType and GeographicType user-defined, ProjectionGeoKey
    // 16125 (UTM zone 25S), the GRS 80 ellipsoid by its axes.
    const GeoTiffTags tags = KeyBuilder()
                                 .code(kGTModelType, 1).code(kGeographicType, 32767).code(kGeogEllipsoid, 32767)
                                 .number(kGeogSemiMajorAxis, 6378137.0).number(kGeogInvFlattening, 298.257222101)
                                 .code(kProjectedCSType, 32767).code(kProjection, 16125)
                                 .text(kGTCitation, "UTM Zone 25, Southern Hemisphere").tags();
    const DemGeodesy mine = dem_geodesy(test::dem_around(tags, 293770, 9115766, 90, 90));
    const DemGeodesy epsg = dem_geodesy(test::dem_around(test::epsg_projected_keys(31985), 293770, 9115766, 90, 90));
    EXPECT_EQ(mine.center.lat_deg, epsg.center.lat_deg);
    EXPECT_EQ(mine.center.lon_deg, epsg.center.lon_deg);
    EXPECT_EQ(mine.convergence_deg, epsg.convergence_deg);
    EXPECT_NE(mine.crs_description.find("user-defined UTM zone 25S on GRS 1980"), std::string::npos)
        << mine.crs_description;
}

// ---- A user-defined Transverse Mercator against GeoConvert ----------------------------------

TEST(GeodesyUserDefined, TransverseMercatorMatchesShiftedUtm) {
    HILLSHADOW_NEED_TOOLS(test::have_program("GeoConvert"), "GeoConvert");
    // lon0 10.5, k0 0.9999, FE 300 km, FN -200 km on WGS 84. TM's geometry depends only on
    // lon - lon0, and its coordinates scale with k0, so the same point in UTM zone 31 (central
    // meridian 3) is at lon - 7.5 with coordinates rescaled by 0.9996 / 0.9999.
    const double lon0 = 10.5, k0 = 0.9999, fe = 300000, fn = -200000;
    const GeoTiffTags tags = KeyBuilder()
                                 .code(kGTModelType, 1).code(kGeographicType, 4326).code(kProjectedCSType, 32767)
                                 .code(kProjection, 32767).code(kProjCoordTrans, 1)
                                 .number(kProjNatOriginLong, lon0).number(kProjNatOriginLat, 0.0)
                                 .number(kProjScaleAtNatOrigin, k0).number(kProjFalseEasting, fe)
                                 .number(kProjFalseNorthing, fn).tags();
    MaxError position("user-defined TM centre vs GeoConvert (deg)");
    MaxError convergence("user-defined TM gamma vs GeoConvert -c (deg)");
    const std::pair<double, double> points[] = {{550000, 4900000}, {100000, 6300000}, {300000, -500000}};
    for (const auto& [e, n] : points) {
        const double scale = 0.9996 / k0;
        const std::string input = "31n " + fmt(500000 + (e - fe) * scale) + " " + fmt((n - fn) * scale) + "\\n";
        const auto ll = test::pipe_numbers(input, "GeoConvert -g -p 9");
        const auto gk = test::pipe_numbers(input, "GeoConvert -c -p 8 -z 31n");
        ASSERT_EQ(ll.size(), 2u);
        ASSERT_EQ(gk.size(), 2u);
        const DemGeodesy g = dem_geodesy(test::dem_around(tags, e, n, 25, 25));
        position.add(g.center.lat_deg - ll[0]);
        position.add(test::lon_diff(g.center.lon_deg - lon0 + 3.0, ll[1]));
        convergence.add(g.convergence_deg - gk[0]);
        EXPECT_NEAR(g.center.lat_deg, ll[0], kPositionTolerance);
        EXPECT_NEAR(test::lon_diff(g.center.lon_deg - lon0 + 3.0, ll[1]), 0.0, kPositionTolerance);
        EXPECT_NEAR(g.convergence_deg, gk[0], kConvergenceTolerance);
    }
}

// ---- Grid azimuths --------------------------------------------------------------------------

TEST(GeodesyAzimuth, GridEqualsTrueMinusConvergence) {
    EXPECT_DOUBLE_EQ(grid_azimuth_from_true(10.0, 2.5), 7.5);
    EXPECT_DOUBLE_EQ(grid_azimuth_from_true(1.0, 2.5), 358.5);
    EXPECT_DOUBLE_EQ(grid_azimuth_from_true(359.0, -2.0), 1.0);
    EXPECT_DOUBLE_EQ(grid_azimuth_from_true(-90.0, 0.0), 270.0);
}

TEST(GeodesyAzimuth, GridNorthAndEastOfAUtmPoint) {
    HILLSHADOW_NEED_TOOLS(test::have_program("GeoConvert") && test::have_program("GeodSolve"),
        "GeoConvert or GeodSolve");
    // True azimuths (GeodSolve) of 10 m steps up and right in the grid of zone 31N, far east of
    // the central meridian (gamma about 2.7 degrees): grid azimuths must come out 0 and 90.
    const double e = 800000, n = 5000000;
    const auto ll = test::pipe_numbers("31n " + fmt(e) + " " + fmt(n) + "\\n31n " + fmt(e) + " " + fmt(n + 10) +
                                           "\\n31n " + fmt(e + 10) + " " + fmt(n) + "\\n",
                                       "GeoConvert -g -p 9");
    ASSERT_EQ(ll.size(), 6u);
    const auto up = test::geodsolve_inverse(ll[0], ll[1], ll[2], ll[3]);
    const auto right = test::geodsolve_inverse(ll[0], ll[1], ll[4], ll[5]);
    ASSERT_EQ(up.size(), 3u);
    ASSERT_EQ(right.size(), 3u);
    const Dem dem = test::dem_around(test::epsg_projected_keys(32631), e, n, 10, 10);
    const double gamma = dem_geodesy(dem).convergence_deg;
    EXPECT_NEAR(gamma, 2.7019556309980, 1e-9);
    EXPECT_NEAR(std::remainder(grid_azimuth_from_true(up[0], gamma), 360.0), 0.0, 1e-5);
    EXPECT_NEAR(grid_azimuth_from_true(right[0], gamma), 90.0, 1e-5);
}

// ---- Errors ---------------------------------------------------------------------------------

TEST(GeodesyErrors, UnknownCrsIsNamedAndPixelSizeFallsBack) {
    // EPSG:3999 is no CRS in PROJ's database.
    const Dem unknown = test::dem_around(test::epsg_projected_keys(3999), 700000, 6600000, 25, 20);
    EXPECT_EQ(error_of(unknown), "EPSG:3999 is not in PROJ's database: cannot locate CRS "
                                 "'EPSG:3999' on the ellipsoid: give --lat/--lon (and --convergence)");
    EXPECT_THROW(pixel_to_geographic(unknown, 1.5, 1.5), Error);
    const GroundPixelSize px = ground_pixel_size(unknown);
    EXPECT_EQ(px.x, 25.0);
    EXPECT_EQ(px.y, 20.0);
    EXPECT_NE(px.source.find("units of CRS 'EPSG:3999'"), std::string::npos) << px.source;

    const GeoTiffTags unknown_method = KeyBuilder().code(kGTModelType, 1).code(kGeographicType, 4326)
                                           .code(kProjectedCSType, 32767).code(kProjCoordTrans, 99)
                                           .text(kPCSCitation, "My projection").tags();
    EXPECT_EQ(error_of(test::dem_around(unknown_method, 0, 0, 1, 1)),
              "unsupported projection (ProjCoordTransGeoKey 99): cannot locate CRS 'My projection' on the "
              "ellipsoid: give --lat/--lon (and --convergence)");
}

TEST(GeodesyErrors, NoCrsAndNoGeotransform) {
    Dem bare = test::dem_around(GeoTiffTags{}, 100, 100, 10, 10);
    EXPECT_EQ(error_of(bare), "the DEM has no CRS (geotransform only): cannot locate CRS 'none' on the "
                              "ellipsoid: give --lat/--lon (and --convergence)");
    const GroundPixelSize px = ground_pixel_size(bare);
    EXPECT_EQ(px.x, 10.0);
    EXPECT_EQ(px.source, "geotransform (no CRS)");
    bare.georef.geotransform.reset();
    EXPECT_EQ(error_of(bare), "the DEM has no geotransform");
    EXPECT_THROW(ground_pixel_size(bare), Error);
    EXPECT_THROW(pixel_to_geographic(bare, 0, 0), Error);
}

TEST(GeodesyErrors, MissingEllipsoidOrParametersOfAUserDefinedProjection) {
    const GeoTiffTags no_ellipsoid = KeyBuilder().code(kGTModelType, 1).code(kProjectedCSType, 32767)
                                         .code(kProjCoordTrans, 1).tags();
    EXPECT_NE(error_of(test::dem_around(no_ellipsoid, 0, 0, 1, 1)).find("ellipsoid of the user-defined projection"),
              std::string::npos);
    const GeoTiffTags bad_k0 = KeyBuilder().code(kGTModelType, 1).code(kGeographicType, 4326)
                                   .code(kProjectedCSType, 32767).code(kProjCoordTrans, 1)
                                   .number(kProjScaleAtNatOrigin, -1.0).tags();
    EXPECT_NE(error_of(test::dem_around(bad_k0, 0, 0, 1, 1)).find("invalid projection parameters"),
              std::string::npos);
}

}  // namespace
}  // namespace hillshadow
