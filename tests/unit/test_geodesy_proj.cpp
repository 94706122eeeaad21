// The CRS room on PROJ: EPSG codes that the former hand-written model did not know, against
// GeographicLib's own projections (positions and the convergence to 1e-10 degrees, closer than
// proj -V's 8 decimals); units of coordinates and heights (ProjLinearUnits, vertical CRSs,
// VerticalUnitsGeoKey); compound CRSs; equivalence of context CRSs; what is not located.
#include <GeographicLib/AlbersEqualArea.hpp>
#include <GeographicLib/LambertConformalConic.hpp>
#include <GeographicLib/PolarStereographic.hpp>
#include <GeographicLib/TransverseMercator.hpp>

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
using test::KeyBuilder;
using test::MaxError;
using namespace hillshadow::sun;

constexpr double kTight = 1e-10;  // degrees
constexpr double kUsFoot = 1200.0 / 3937.0;

struct Reference {
    double lat, lon, gamma;
};

void expect_located_as(const DemGeodesy& g, const Reference& r, MaxError& position, MaxError& convergence,
                       const std::string& what) {
    position.add(g.center.lat_deg - r.lat);
    position.add(test::lon_diff(g.center.lon_deg, r.lon));
    convergence.add(g.convergence_deg - r.gamma);
    EXPECT_NEAR(g.center.lat_deg, r.lat, kTight) << what;
    EXPECT_NEAR(test::lon_diff(g.center.lon_deg, r.lon), 0.0, kTight) << what;
    EXPECT_NEAR(g.convergence_deg, r.gamma, kTight) << what;
}

Dem epsg_dem(int code, double x, double y, double pixel = 30) {
    return test::dem_around(test::epsg_projected_keys(code), x, y, pixel, pixel);
}

// ---- EPSG codes through PROJ's database, against GeographicLib --------------------------------

TEST(GeodesyProj, NationalGridsMatchGeographicLib) {
    MaxError position("EPSG 27700/2154/3310/3031/3413 centre vs GeographicLib (deg)");
    MaxError convergence("EPSG 27700/2154/3310/3031/3413 gamma vs GeographicLib (deg)");
    {  // British National Grid: Transverse Mercator on Airy 1830 with an origin latitude.
        const double a = 6377563.396, f = 1 / 299.3249646, k0 = 0.9996012717, lat0 = 49, lon0 = -2;
        const GeographicLib::TransverseMercator tm(a, f, k0);
        double x0 = 0, y0 = 0;
        tm.Forward(lon0, lat0, lon0, x0, y0);
        for (const auto& [e, n] : {std::pair{530000.0, 180000.0}, {150000.0, 900000.0}, {650000.0, 1200000.0}}) {
            Reference r{};
            double k = 0;
            tm.Reverse(lon0, e - 400000, n + 100000 + y0, r.lat, r.lon, r.gamma, k);
            const DemGeodesy g = dem_geodesy(epsg_dem(27700, e, n));
            expect_located_as(g, r, position, convergence, "EPSG:27700");
            EXPECT_NE(g.crs_description.find("OSGB36 / British National Grid on Airy 1830"), std::string::npos)
                << g.crs_description;
        }
    }
    {  // Lambert-93: LCC 2SP on GRS 80, false origin 46.5 N 3 E.
        const double a = 6378137, f = 1 / 298.257222101;
        const GeographicLib::LambertConformalConic lcc(a, f, 49, 44, 1);
        double x0 = 0, y0 = 0;
        lcc.Forward(3, 46.5, 3, x0, y0);
        for (const auto& [e, n] : {std::pair{1020000.0, 6400000.0}, {150000.0, 7100000.0}}) {
            Reference r{};
            double k = 0;
            lcc.Reverse(3, e - 700000, n - 6600000 + y0, r.lat, r.lon, r.gamma, k);
            expect_located_as(dem_geodesy(epsg_dem(2154, e, n)), r, position, convergence, "EPSG:2154");
        }
    }
    {  // California Albers: equal-area, not conformal; meridians still cross parallels at right angles.
        const double a = 6378137, f = 1 / 298.257222101;
        const GeographicLib::AlbersEqualArea albers(a, f, 34, 40.5, 1);
        double x0 = 0, y0 = 0;
        albers.Forward(-120, 0, -120, x0, y0);
        for (const auto& [e, n] : {std::pair{170000.0, -430000.0}, {-300000.0, 300000.0}}) {
            Reference r{};
            double k = 0;
            albers.Reverse(-120, e, n + 4000000 + y0, r.lat, r.lon, r.gamma, k);
            expect_located_as(dem_geodesy(epsg_dem(3310, e, n)), r, position, convergence, "EPSG:3310");
        }
    }
    {  // Polar stereographic variant B: Antarctic (71 S, lon0 0) and NSIDC north (70 N, lon0 -45).
        const double a = 6378137, f = 1 / 298.257223563;
        for (const auto& [code, lat_ts, lon0, e, n] :
             {std::tuple{3031, 71.0, 0.0, 1449000.0, 849000.0}, {3413, 70.0, -45.0, 159000.0, -1909000.0}}) {
            GeographicLib::PolarStereographic ps(a, f, 1);
            ps.SetScale(lat_ts, 1);
            Reference r{};
            double k = 0;
            ps.Reverse(code == 3413, e, n, r.lat, r.lon, r.gamma, k);
            r.lon += lon0;
            expect_located_as(dem_geodesy(epsg_dem(code, e, n)), r, position, convergence, "EPSG:" + std::to_string(code));
        }
    }
}

TEST(GeodesyProj, NorthingFirstEpsgAxesAreReadInGisOrder) {
    // EPSG:3035 and 31467 put northing first; GeoTIFF coordinates are easting, northing.
    const DemGeodesy laea = dem_geodesy(epsg_dem(3035, 4321000, 3210000, 100));
    EXPECT_NEAR(laea.center.lat_deg, 52.0, 1e-12);
    EXPECT_NEAR(laea.center.lon_deg, 10.0, 1e-12);
    EXPECT_NEAR(laea.convergence_deg, 0.0, 1e-12);  // on the central meridian
    EXPECT_NE(laea.crs_description.find("ETRS89-extended / LAEA Europe on GRS 1980"), std::string::npos)
        << laea.crs_description;
    const DemGeodesy gk = dem_geodesy(epsg_dem(31467, 3500000, 5500000));  // zone 3: 9 E
    EXPECT_NEAR(gk.center.lon_deg, 9.0, 1e-12);
    EXPECT_NEAR(gk.center.lat_deg, 49.6, 0.1);
}

TEST(GeodesyProj, ConvergenceNearThePoleStaysFinite) {
    // UPS North (E,N) a few metres from the pole: the step along the meridian shrinks.
    const DemGeodesy g = dem_geodesy(epsg_dem(5041, 2000003, 2000004, 1));
    EXPECT_GT(g.center.lat_deg, 89.9999);
    EXPECT_TRUE(std::isfinite(g.convergence_deg));
    // UPS North's meridian convergence is the longitude (GeographicLib's UPS: gamma = lon).
    EXPECT_NEAR(std::remainder(g.convergence_deg - g.center.lon_deg, 360.0), 0.0, 1e-6);
}

// ---- Units ------------------------------------------------------------------------------------

TEST(GeodesyProj, FootCrsGivesGroundMetres) {
    // EPSG:2228 is in US survey feet: 100 ft pixels are 30.48 m (times the grid scale).
    const Dem dem = epsg_dem(2228, 6500000, 2100000, 100);
    const CrsInfo info = crs_info(dem.georef);
    ASSERT_TRUE(info.horizontal);
    EXPECT_EQ(info.horizontal->name, "US survey foot");
    EXPECT_NEAR(info.horizontal->si, kUsFoot, 1e-15);
    const DemGeodesy g = dem_geodesy(dem);
    EXPECT_NEAR(g.pixel.x, 100 * kUsFoot, 100 * kUsFoot * 2e-4);
    EXPECT_NEAR(g.pixel.y, 100 * kUsFoot, 100 * kUsFoot * 2e-4);
    EXPECT_EQ(info.vertical.name, "metre");
    EXPECT_FALSE(info.vertical_declared);
    EXPECT_EQ(height_units_per_pixel_unit(dem), 1.0);  // heights in metres over ground metres
}

TEST(GeodesyProj, LinearUnitKeyOverridesTheEpsgUnit) {
    // UTM 31N with ProjLinearUnits = foot (9002): the same point, its coordinates in feet.
    const GeoTiffTags feet = KeyBuilder().code(kGTModelType, 1).code(kProjectedCSType, 32631)
                                 .code(kProjLinearUnits, 9002).tags();
    const DemGeodesy in_feet = dem_geodesy(test::dem_around(feet, 800000 / 0.3048, 5000000 / 0.3048, 100, 100));
    const DemGeodesy in_metres = dem_geodesy(epsg_dem(32631, 800000, 5000000, 30.48));
    EXPECT_NEAR(in_feet.center.lat_deg, in_metres.center.lat_deg, 1e-12);
    EXPECT_NEAR(in_feet.center.lon_deg, in_metres.center.lon_deg, 1e-12);
    EXPECT_NEAR(in_feet.convergence_deg, in_metres.convergence_deg, 1e-12);
    EXPECT_NEAR(in_feet.pixel.x, in_metres.pixel.x, 1e-9);
    EXPECT_EQ(crs_info(test::dem_around(feet, 0, 0, 1, 1).georef).horizontal->name, "foot");
}

TEST(GeodesyProj, HeightUnitsFromAVerticalCrsOrVerticalUnitsKey) {
    const auto keys = [](int vertical_cs, int vertical_units) {
        KeyBuilder b;
        b.code(kGTModelType, 1).code(kProjectedCSType, 26911);
        if (vertical_cs) b.code(kVerticalCSType, vertical_cs);
        if (vertical_units) b.code(kVerticalUnits, vertical_units);
        return test::dem_around(b.tags(), 390000, 3817500, 30, 30);
    };
    // NAVD88 height (metres) and NAVD88 height (ftUS).
    const Dem navd88 = keys(5703, 0), navd88_ft = keys(6360, 0);
    EXPECT_EQ(crs_info(navd88.georef).name, "EPSG:26911+5703");
    EXPECT_EQ(crs_info(navd88.georef).vertical.name, "metre");
    EXPECT_TRUE(crs_info(navd88.georef).vertical_declared);
    EXPECT_EQ(height_units_per_metre(navd88.georef), 1.0);
    EXPECT_EQ(crs_info(navd88_ft.georef).vertical.name, "US survey foot");
    EXPECT_NEAR(height_units_per_metre(navd88_ft.georef), 3937.0 / 1200.0, 1e-12);
    EXPECT_NEAR(height_units_per_pixel_unit(navd88_ft), 3937.0 / 1200.0, 1e-12);
    EXPECT_NE(dem_geodesy(navd88_ft).crs_description.find("NAD83 / UTM zone 11N + NAVD88 height (ftUS)"),
              std::string::npos);
    // The horizontal part alone locates the DEM.
    EXPECT_EQ(dem_geodesy(navd88_ft).center.lat_deg, dem_geodesy(keys(0, 0)).center.lat_deg);
    // VerticalUnitsGeoKey: international feet, alone or overriding the vertical CRS's metres.
    EXPECT_NEAR(height_units_per_metre(keys(0, 9002).georef), 1 / 0.3048, 1e-12);
    EXPECT_NEAR(height_units_per_metre(keys(5703, 9002).georef), 1 / 0.3048, 1e-12);
    EXPECT_EQ(crs_info(keys(0, 9002).georef).vertical.name, "foot");
    EXPECT_EQ(height_units_per_metre(keys(0, 9001).georef), 1.0);
    EXPECT_EQ(height_units_per_metre(keys(0, 0).georef), 1.0);
}

TEST(GeodesyProj, HeightsInFeetWithoutALocatedCrs) {
    // An engineering CRS in metres with heights in feet: the geotransform's metres stand in.
    const GeoTiffTags local = KeyBuilder().text(kGTCitation, "Mine grid").code(kProjLinearUnits, 9001)
                                  .code(kVerticalUnits, 9002).tags();
    const Dem dem = test::dem_around(local, 1000, 2000, 5, 5);
    const CrsInfo info = crs_info(dem.georef);
    EXPECT_TRUE(info.declared);
    EXPECT_FALSE(info.located);
    EXPECT_EQ(info.name, "Mine grid");
    EXPECT_EQ(info.why_not, "an engineering (local) CRS has no latitude and longitude");
    EXPECT_NEAR(height_units_per_pixel_unit(dem), 1 / 0.3048, 1e-12);
    // No CRS at all: pixel sizes are in height units, whatever they are.
    Dem bare = test::dem_around(KeyBuilder().code(kVerticalUnits, 9002).tags(), 0, 0, 1, 1);
    EXPECT_FALSE(crs_info(bare.georef).declared);
    EXPECT_EQ(height_units_per_pixel_unit(bare), 1.0);
}

// ---- Equivalence and failures ---------------------------------------------------------------

TEST(GeodesyProj, EquivalentCrsIsProjsEquivalence) {
    const Georef utm31 = epsg_dem(32631, 500000, 5000000).georef;
    const Georef utm32 = epsg_dem(32632, 500000, 5000000).georef;
    EXPECT_EQ(equivalent_crs(utm31, utm31), true);
    EXPECT_EQ(equivalent_crs(utm31, utm32), false);
    // A compound CRS's horizontal part with heights in metres is the same CRS for a mosaic...
    const Georef nad83 = epsg_dem(26911, 390000, 3817500).georef;
    const GeoTiffTags compound = KeyBuilder().code(kGTModelType, 1).code(kProjectedCSType, 26911)
                                     .code(kVerticalCSType, 5703).tags();
    EXPECT_EQ(equivalent_crs(nad83, test::dem_around(compound, 390000, 3817500, 30, 30).georef), true);
    // ... but not with heights in feet.
    const GeoTiffTags feet = KeyBuilder().code(kGTModelType, 1).code(kProjectedCSType, 26911)
                                 .code(kVerticalCSType, 6360).tags();
    EXPECT_EQ(equivalent_crs(nad83, test::dem_around(feet, 390000, 3817500, 30, 30).georef), false);
    // Not located: no answer.
    EXPECT_FALSE(equivalent_crs(nad83, test::dem_around(GeoTiffTags{}, 0, 0, 1, 1).georef).has_value());
}

TEST(GeodesyProj, WhatPROJCannotLocateIsNamed) {
    // A vertical CRS code as the projected CRS, a geocentric model.
    EXPECT_EQ(error_of(epsg_dem(5703, 0, 0)), "EPSG:5703 is a vertical CRS: cannot locate CRS 'EPSG:5703' on the "
                                              "ellipsoid: give --lat/--lon (and --convergence)");
    const GeoTiffTags geocentric = KeyBuilder().code(kGTModelType, 3).code(kGeographicType, 4326).tags();
    EXPECT_EQ(error_of(test::dem_around(geocentric, 0, 0, 1, 1)),
              "unsupported GTModelTypeGeoKey 3: cannot locate CRS 'EPSG:4326' on the ellipsoid: give "
              "--lat/--lon (and --convergence)");
}

}  // namespace
}  // namespace hillshadow
