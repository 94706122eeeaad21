// User-defined Lambert Conformal Conic, Polar Stereographic and Transverse Mercator (with an
// origin latitude and foot units) against PROJ (gdaltransform for positions, `proj -V` for the
// convergence); Web Mercator and geographic pixel sizes against GeodSolve.
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "hillshadow/error.hpp"
#include "hillshadow/geodesy.hpp"
#include "sun/geokeys.hpp"
#include "unit/test_geodesy_support.hpp"

namespace hillshadow {
namespace {

using test::fmt;
using test::KeyBuilder;
using test::MaxError;
using namespace hillshadow::sun;

constexpr double kPi = 3.14159265358979323846;

bool have_proj_tools() { return test::have_program("gdaltransform") && test::have_program("proj"); }

/// PROJ's inverse of (x, y): {lon, lat}, on the projection's own ellipsoid (no datum shift).
std::vector<double> proj_inverse(const std::string& proj, const std::string& ellps, double x, double y) {
    return test::pipe_numbers(fmt(x) + " " + fmt(y) + "\\n", "gdaltransform -s_srs '" + proj +
                                                              "' -t_srs '+proj=longlat " + ellps + "'");
}

/// `proj -V`'s meridian convergence at (lon, lat), the value in brackets on its "Convergence" line.
std::optional<double> proj_convergence(const std::string& proj, double lon, double lat) {
    const std::string line = fmt(lon) + " " + fmt(lat) + "\\n";
    const auto out = test::run("printf '%b' '" + line + "' | proj -V " + proj + " 2>/dev/null");
    if (!out) return std::nullopt;
    const auto at = out->find("Convergence");
    if (at == std::string::npos) return std::nullopt;
    const auto open = out->find('[', at);
    return open == std::string::npos ? std::nullopt : std::optional(std::strtod(out->c_str() + open + 1, nullptr));
}

struct ProjCase {
    const char* name;
    GeoTiffTags tags;
    std::string proj;   // the same CRS as a PROJ string
    std::string ellps;  // its ellipsoid, for the geographic target
    double x, y;        // a point, in the CRS's units
};

std::vector<ProjCase> projection_cases() {
    const auto base = [](int method) {
        return KeyBuilder().code(kGTModelType, 1).code(kProjectedCSType, 32767).code(kProjection, 32767)
            .code(kProjCoordTrans, method);
    };
    std::vector<ProjCase> cases;
    cases.push_back({"Lambert-93 (LCC 2SP, GRS 80 by code)",
                     base(8).code(kGeogEllipsoid, 7019).number(kProjStdParallel1, 49).number(kProjStdParallel2, 44)
                         .number(kProjFalseOriginLat, 46.5).number(kProjFalseOriginLong, 3)
                         .number(kProjFalseOriginEasting, 700000).number(kProjFalseOriginNorthing, 6600000).tags(),
                     "+proj=lcc +lat_0=46.5 +lon_0=3 +lat_1=49 +lat_2=44 +x_0=700000 +y_0=6600000 +ellps=GRS80",
                     "+ellps=GRS80", 1020000, 6400000});
    cases.push_back({"LCC 1SP (WGS 84 datum code)",
                     base(9).code(kGeogGeodeticDatum, 6326).number(kProjNatOriginLat, 45)
                         .number(kProjNatOriginLong, -100)
                         .number(kProjScaleAtNatOrigin, 0.9998).number(kProjFalseEasting, 1000000)
                         .number(kProjFalseNorthing, 200000).tags(),
                     "+proj=lcc +lat_1=45 +lat_0=45 +lon_0=-100 +k_0=0.9998 +x_0=1000000 +y_0=200000 +ellps=WGS84",
                     "+ellps=WGS84", 1450000, 650000});
    cases.push_back({"polar stereographic variant A, north",
                     base(15).code(kGeographicType, 4326).number(kProjNatOriginLat, 90)
                         .number(kProjStraightVertPoleLong, -45)
                         .number(kProjScaleAtNatOrigin, 0.994).number(kProjFalseEasting, 2000000)
                         .number(kProjFalseNorthing, 2000000).tags(),
                     "+proj=stere +lat_0=90 +lon_0=-45 +k=0.994 +x_0=2000000 +y_0=2000000 +ellps=WGS84",
                     "+ellps=WGS84", 1300000, 2400000});
    cases.push_back({"polar stereographic variant B, north (as EPSG:3413)",
                     base(15).code(kGeographicType, 4326).number(kProjNatOriginLat, 70)
                         .number(kProjStraightVertPoleLong, -45)
                         .number(kProjScaleAtNatOrigin, 1).tags(),
                     "+proj=stere +lat_0=90 +lat_ts=70 +lon_0=-45 +x_0=0 +y_0=0 +ellps=WGS84",
                     "+ellps=WGS84", -1338395.73, -937154.78});
    cases.push_back({"polar stereographic variant B, south (as EPSG:3031)",
                     base(15).code(kGeographicType, 4326).number(kProjNatOriginLat, -71)
                         .number(kProjStraightVertPoleLong, 0)
                         .number(kProjScaleAtNatOrigin, 1).tags(),
                     "+proj=stere +lat_0=-90 +lat_ts=-71 +lon_0=0 +x_0=0 +y_0=0 +ellps=WGS84",
                     "+ellps=WGS84", 1200000, -900000});
    cases.push_back({"British National Grid (TM with origin latitude, Airy by code)",
                     base(1).code(kGeogEllipsoid, 7001).number(kProjNatOriginLat, 49).number(kProjNatOriginLong, -2)
                         .number(kProjScaleAtNatOrigin, 0.9996012717).number(kProjFalseEasting, 400000)
                         .number(kProjFalseNorthing, -100000).tags(),
                     "+proj=tmerc +lat_0=49 +lon_0=-2 +k=0.9996012717 +x_0=400000 +y_0=-100000 +ellps=airy",
                     "+ellps=airy", 530000, 180000});
    cases.push_back({"TM in US survey feet, Clarke 1866 by axes",
                     base(1).code(kGeographicType, 32767).number(kGeogSemiMajorAxis, 6378206.4)
                         .number(kGeogSemiMinorAxis, 6356583.8).code(kProjLinearUnits, 9003)
                         .number(kProjNatOriginLat, 31).number(kProjNatOriginLong, -110.1666666666667)
                         .number(kProjScaleAtNatOrigin, 0.9999).number(kProjFalseEasting, 500000).tags(),
                     "+proj=tmerc +lat_0=31 +lon_0=-110.1666666666667 +k=0.9999 +x_0=152400.3048006096 +y_0=0 "
                     "+ellps=clrk66 +units=us-ft",
                     "+ellps=clrk66", 730000, 420000});
    return cases;
}

TEST(GeodesyProjections, PositionAndConvergenceMatchProj) {
    HILLSHADOW_NEED_TOOLS(have_proj_tools(), "gdaltransform or proj");
    MaxError position("LCC/PS/TM centre vs gdaltransform (deg)"), convergence("LCC/PS/TM gamma vs proj -V (deg)");
    for (const ProjCase& c : projection_cases()) {
        const auto ll = proj_inverse(c.proj, c.ellps, c.x, c.y);
        ASSERT_GE(ll.size(), 2u) << c.name;
        const auto gamma = proj_convergence(c.proj, ll[0], ll[1]);
        ASSERT_TRUE(gamma) << c.name;
        const DemGeodesy g = dem_geodesy(test::dem_around(c.tags, c.x, c.y, 50, 50));
        position.add(g.center.lat_deg - ll[1]);
        position.add(test::lon_diff(g.center.lon_deg, ll[0]));
        convergence.add(g.convergence_deg - *gamma);
        EXPECT_NEAR(g.center.lat_deg, ll[1], 1e-9) << c.name;
        EXPECT_NEAR(test::lon_diff(g.center.lon_deg, ll[0]), 0.0, 1e-9) << c.name;
        EXPECT_NEAR(g.convergence_deg, *gamma, 1e-7) << c.name;  // proj -V prints 8 decimals
        EXPECT_NE(g.crs_description.find("user-defined"), std::string::npos) << g.crs_description;
    }
}

TEST(GeodesyProjections, PixelToGeographicUsesPixelCentres) {
    HILLSHADOW_NEED_TOOLS(have_proj_tools(), "gdaltransform or proj");
    const ProjCase c = projection_cases().front();
    const Dem dem = test::dem_around(c.tags, c.x, c.y, 50, 50, 4, 6);
    // Pixel (0, 0)'s centre is half a pixel in from the top-left corner.
    const auto& gt = *dem.georef.geotransform;
    const auto ll = proj_inverse(c.proj, c.ellps, gt[0] + 0.5 * gt[1], gt[3] + 0.5 * gt[5]);
    ASSERT_GE(ll.size(), 2u);
    const GeoPoint p = pixel_to_geographic(dem, 0.5, 0.5);
    EXPECT_NEAR(p.lat_deg, ll[1], 1e-9);
    EXPECT_NEAR(p.lon_deg, ll[0], 1e-9);
}

TEST(GeodesyProjections, ParametersServeForAnUnknownEpsgCode) {
    // EPSG:3999 is not in PROJ's database, but the parameters (Lambert-93's) are spelled out.
    const GeoTiffTags tags = KeyBuilder().code(kGTModelType, 1).code(kProjectedCSType, 3999)
                                 .code(kProjCoordTrans, 8).code(kGeogEllipsoid, 7019)
                                 .number(kProjStdParallel1, 49).number(kProjStdParallel2, 44)
                                 .number(kProjFalseOriginLat, 46.5).number(kProjFalseOriginLong, 3)
                                 .number(kProjFalseOriginEasting, 700000)
                                 .number(kProjFalseOriginNorthing, 6600000).tags();
    const DemGeodesy by_params = dem_geodesy(test::dem_around(tags, 1020000, 6400000, 50, 50));
    const ProjCase c = projection_cases().front();
    const DemGeodesy user_defined = dem_geodesy(test::dem_around(c.tags, c.x, c.y, 50, 50));
    EXPECT_EQ(by_params.center.lat_deg, user_defined.center.lat_deg);
    EXPECT_EQ(by_params.center.lon_deg, user_defined.center.lon_deg);
    EXPECT_NE(by_params.crs_description.find("('EPSG:3999')"), std::string::npos) << by_params.crs_description;
}

// ---- Web Mercator ---------------------------------------------------------------------------

TEST(GeodesyWebMercator, PixelScaleAt49North) {
    const double a = 6378137.0, f = 1 / 298.257223563, e2 = f * (2 - f);
    const double lat = 49.0, phi = lat * kPi / 180, y = a * std::asinh(std::tan(phi));
    const DemGeodesy g = dem_geodesy(test::dem_around(test::epsg_projected_keys(3857), 1e6, y, 100, 100));
    EXPECT_NEAR(g.center.lat_deg, lat, 1e-12);
    EXPECT_NEAR(g.center.lon_deg, 1000000 / a * 180 / kPi, 1e-12);
    EXPECT_EQ(g.convergence_deg, 0.0);
    // Grid metres are 1/cos(lat) ground metres on the sphere; on WGS 84 the parallel's radius
    // is N cos(lat) and the meridian's M, reached through d(lat)/dy = cos(lat) / a.
    const double w = std::sqrt(1 - e2 * std::sin(phi) * std::sin(phi));
    EXPECT_NEAR(g.pixel.x, 100 * std::cos(phi) / w, 1e-6);
    EXPECT_NEAR(g.pixel.y, 100 * std::cos(phi) * (1 - e2) / (w * w * w), 1e-3);  // linearised
    EXPECT_NEAR(100 / g.pixel.x, 1.52, 0.005);
    HILLSHADOW_NEED_TOOLS(test::have_program("GeodSolve"), "GeodSolve");  // the checks above have run
    const Dem dem = test::dem_around(test::epsg_projected_keys(3857), 1000000, y, 100, 100);
    const GeoPoint below = pixel_to_geographic(dem, 1.5, 2.5);
    const auto s = test::geodsolve_inverse(g.center.lat_deg, g.center.lon_deg, below.lat_deg, below.lon_deg);
    ASSERT_EQ(s.size(), 3u);
    MaxError size("Web Mercator pixel y vs GeodSolve -i (m)");
    size.add(g.pixel.y - s[2]);
    EXPECT_NEAR(g.pixel.y, s[2], 1e-6);
}

// UTM is conformal: its pixels are square. The two neighbour distances differ by the scale's
// change over one pixel (1.4e-9 at 10 km from the central meridian, 4e-8 at 300 km for 10 m
// pixels), and are then made one size; Web Mercator's ellipsoidal pixels (above) are not square.
TEST(GeodesyProjections, ConformalPixelsAreSquare) {
    for (const double easting : {510240.0, 800000.0}) {
        const DemGeodesy g = dem_geodesy(test::dem_around(test::epsg_projected_keys(32616), easting, 4e6, 10, 10));
        EXPECT_EQ(g.pixel.x, g.pixel.y) << easting;
        // The UTM scale k0 (1 + x^2 / 2R^2), R about 6371 km: ground = 10 / k.
        const double x = easting - 500000.0, k = 0.9996 * (1 + x * x / (2 * 6371e3 * 6371e3));
        EXPECT_NEAR(g.pixel.x, 10 / k, 1e-4) << easting;
    }
    const DemGeodesy mercator = dem_geodesy(test::dem_around(test::epsg_projected_keys(3857), 1e6, 6e6, 100, 100));
    EXPECT_GT(std::abs(mercator.pixel.x - mercator.pixel.y), 1e-3 * mercator.pixel.x);
}

// ---- Geographic CRSs ------------------------------------------------------------------------

TEST(GeodesyGeographic, PixelSizeMatchesGeodSolve) {
    HILLSHADOW_NEED_TOOLS(test::have_program("GeodSolve"), "GeodSolve");
    struct Case {
        GeoTiffTags tags;
        std::string ellipsoid_option;  // GeodSolve -e a f
        double lon, lat, dlon, dlat;
    };
    const Case cases[] = {
        {test::epsg_geographic_keys(4326), "", 5.5, 45.5, 0.0020005555555555553, 0.0020005555555555553},
        {test::epsg_geographic_keys(4269), "-e 6378137 1/298.257222101", -84.2, 36.6, 1 / 1200.0, 1 / 1200.0},
        {test::epsg_geographic_keys(4258), "-e 6378137 1/298.257222101", 24.0, 69.9, 1 / 120.0, 1 / 240.0},
        {KeyBuilder().code(kGTModelType, 2).code(kGeographicType, 32767).number(kGeogSemiMajorAxis, 6378388)
             .number(kGeogInvFlattening, 297).tags(), "-e 6378388 1/297", -60.0, -35.0, 0.01, 0.005},
    };
    MaxError size("geographic pixel size vs GeodSolve -i (m)");
    for (const Case& c : cases) {
        const Dem dem = test::dem_around(c.tags, c.lon, c.lat, c.dlon, c.dlat);
        const DemGeodesy g = dem_geodesy(dem);
        EXPECT_DOUBLE_EQ(g.center.lat_deg, c.lat);
        EXPECT_DOUBLE_EQ(g.center.lon_deg, c.lon);
        EXPECT_EQ(g.convergence_deg, 0.0);
        const auto sx = test::geodsolve_inverse(c.lat, c.lon, c.lat, c.lon + c.dlon, c.ellipsoid_option);
        const auto sy = test::geodsolve_inverse(c.lat, c.lon, c.lat - c.dlat, c.lon, c.ellipsoid_option);
        ASSERT_EQ(sx.size(), 3u);
        ASSERT_EQ(sy.size(), 3u);
        size.add(g.pixel.x - sx[2]);
        size.add(g.pixel.y - sy[2]);
        EXPECT_NEAR(g.pixel.x, sx[2], 1e-6) << g.crs_description;
        EXPECT_NEAR(g.pixel.y, sy[2], 1e-6) << g.crs_description;
    }
}

TEST(GeodesyGeographic, WithoutTagsTheGeorefFieldsSuffice) {
    Dem dem = test::dem_around(GeoTiffTags{}, 10.0, 50.0, 0.001, 0.001);
    dem.georef.geographic = true;
    dem.georef.epsg = 4326;
    dem.georef.ellipsoid = Ellipsoid{};
    EXPECT_EQ(dem_geodesy(dem).center.lat_deg, 50.0);
    Dem utm = test::dem_around(GeoTiffTags{}, 500000, 5000000, 30, 30);
    utm.georef.projected = true;
    utm.georef.epsg = 32632;
    EXPECT_NEAR(dem_geodesy(utm).center.lon_deg, 9.0, 1e-12);
}

TEST(GeodesyGeographic, UnknownEllipsoidIsTakenAsWgs84) {
    const GeoTiffTags tags = KeyBuilder().code(kGTModelType, 2).code(kGeographicType, 32767).tags();
    const DemGeodesy g = dem_geodesy(test::dem_around(tags, 1.0, 2.0, 0.1, 0.1));
    EXPECT_NE(g.crs_description.find("WGS 84 assumed"), std::string::npos) << g.crs_description;
}

TEST(GeodesyGeographic, NeighbourBeyondThePoleFallsBackToTheOtherSide) {
    // The centre row straddles the south pole's last row: the lower neighbour would be at -90.05.
    const Dem dem = test::dem_around(test::epsg_geographic_keys(4326), 0.0, -89.95, 0.1, 0.1);
    const GroundPixelSize px = ground_pixel_size(dem);
    EXPECT_TRUE(std::isfinite(px.y));
    EXPECT_NEAR(px.y, 11169.3, 1.0);  // 0.1 degree of meridian at the pole (radius a^2 / b)
}

TEST(GeodesyGeographic, PrimeMeridianAndRadians) {
    const GeoTiffTags paris = KeyBuilder().code(kGTModelType, 2).code(kGeographicType, 32767)
                                  .code(kGeogEllipsoid, 7022).code(kGeogPrimeMeridian, 8903)
                                  .number(kGeogPrimeMeridianLong, 2.33722917).tags();
    EXPECT_NEAR(dem_geodesy(test::dem_around(paris, 1.0, 48.0, 0.1, 0.1)).center.lon_deg, 3.33722917, 1e-12);
    const GeoTiffTags radians = KeyBuilder().code(kGTModelType, 2).code(kGeographicType, 4326)
                                    .code(kGeogAngularUnits, 9101).tags();
    const DemGeodesy g = dem_geodesy(test::dem_around(radians, 0.1, 0.8, 1e-5, 1e-5));
    EXPECT_NEAR(g.center.lat_deg, 0.8 * 180 / kPi, 1e-12);
    EXPECT_NEAR(g.center.lon_deg, 0.1 * 180 / kPi, 1e-12);
}

}  // namespace
}  // namespace hillshadow
