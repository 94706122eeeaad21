// Direct-beam irradiation (series products beam and incidence): on tilted planes, where no
// terrain casts a shadow on a point the sun faces, run_series equals the closed form computed
// here from the sun positions and the ESRA model (written out again below, independently of
// src/sun/irradiance.cpp); the measured DNI series and its errors.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "hillshadow/error.hpp"
#include "hillshadow/irradiance.hpp"
#include "hillshadow/series.hpp"
#include "hillshadow/sun.hpp"
#include "hillshadow/time.hpp"
#include "core/smap.hpp"
#include "terrains.hpp"

namespace hillshadow::test {
namespace {

constexpr double kPi = 3.14159265358979323846;

/// ESRA beam normal irradiance (Rigollier et al. 2000), from the paper's equations.
double esra(double elevation_deg, int doy, double linke, double z) {
    if (elevation_deg <= 0) return 0;
    const double h = elevation_deg * kPi / 180;
    const double m = std::exp(-z / 8434.5) / (std::sin(h) + 0.50572 * std::pow(elevation_deg + 6.07995, -1.6364));
    const double dr = m <= 20 ? 1 / (6.6296 + 1.7513 * m - 0.1202 * m * m + 0.0065 * m * m * m - 0.00013 * m * m * m * m)
                              : 1 / (10.4 + 0.718 * m);
    const double eps = 1 + 0.03344 * std::cos(2 * kPi * doy / 365.25 - 0.048869);
    return 1367.0 * eps * std::exp(-0.8662 * linke * m * dr);
}

TEST(Beam, EsraModelMatchesTheEquations) {
    EsraClearSky model;
    model.linke = 3.5;
    model.elevation_m = 800;
    for (double e : {0.5, 3.0, 10.0, 30.0, 60.0, 89.0})
        for (int doy : {1, 100, 172, 355})
            EXPECT_NEAR(esra_dni(e, doy, model), esra(e, doy, 3.5, 800), 1e-9 * esra(e, doy, 3.5, 800));
    EXPECT_EQ(esra_dni(-1.0, 100, model), 0.0);
    // A clear summer noon at sea level, T_LK 3: of the order of 850-950 W/m2.
    EXPECT_GT(esra_dni(65.0, 172, {3.0, 1367.0, 0.0}), 800.0);
    EXPECT_LT(esra_dni(65.0, 172, {3.0, 1367.0, 0.0}), 1000.0);
    EXPECT_THROW(esra_dni(30.0, 1, {0.0, 1367.0, 0.0}), UsageError);
    EXPECT_EQ(day_of_year_utc(0.0), 1);
    EXPECT_EQ(day_of_year_utc(1782000000.0), 172);  // 2026-06-21
    EXPECT_EQ(day_of_year_utc(1735603200.0), 366);  // 2024-12-31
}

TEST(Beam, PlanesOfSeveralSlopesAndAspectsEqualTheClosedForm) {
    // Plane heights a*col + b*row with dyadic a, b: exact floats, so Horn's gradient is exact.
    const double planes[][2] = {{0.0, 0.0}, {0.5, 0.0}, {-0.75, 0.25}, {0.0, -1.5}, {1.25, 1.0}, {-2.0, -0.5}};
    const double px = 2.0, py = 4.0, linke = 3.2, z = 450.0;
    for (const auto& p : planes) {
        Terrain t = blank("plane", 40, 30);
        for (int y = 0; y < t.height; ++y)
            for (int x = 0; x < t.width; ++x) t.at(x, y) = float(p[0] * x + p[1] * y + 300.0);
        // The normal: dz/dx = a / px (east), dz/dy_north = -b / py (rows grow southward).
        const double gx = p[0] / px, gy = -p[1] / py, norm = std::sqrt(1 + gx * gx + gy * gy);
        const double n[3] = {-gx / norm, -gy / norm, 1 / norm};
        std::vector<SeriesSample> samples;
        double beam = 0, normal = 0;
        for (double t0 = 1782000000.0; t0 < 1782000000.0 + 86400; t0 += 1200) {  // 2026-06-21, every 20 min
            SolarInput in;
            in.unix_seconds = t0;
            in.latitude_deg = 46.5;
            in.longitude_deg = 8.0;
            const SolarPosition sp = solar_position(in);
            if (sp.elevation_deg <= 0.5) continue;
            const double az = sp.azimuth_deg * kPi / 180, alt = sp.elevation_deg * kPi / 180;
            const double c = n[0] * std::sin(az) * std::cos(alt) + n[1] * std::cos(az) * std::cos(alt) + n[2] * std::sin(alt);
            if (std::abs(c) < 1e-6) continue;  // grazing: the cast-shadow test is on a knife edge
            SeriesSample s{t0, 1200.0 / 3600, 0.0, canonical_light({sp.azimuth_deg, sp.elevation_deg, px, py, 1.0, 1.0})};
            s.grid_azimuth_deg = sp.azimuth_deg;
            s.altitude_deg = sp.elevation_deg;
            s.dni_wm2 = esra(sp.elevation_deg, 172, linke, z);
            samples.push_back(s);
            if (c > 0) {
                beam += s.dni_wm2 * c * s.weight_hours;
                normal += s.dni_wm2 * s.weight_hours;
            }
        }
        ASSERT_GT(samples.size(), 30u);
        SeriesProducts products;
        products.beam = products.incidence = true;
        products.ground = {0.0, 0.0, px, py, 1.0, 1.0};
        const SeriesResult r =
            run_series(t.h, t.width, t.height, {0, 0, t.width, t.height}, samples, products, ShadowOptions{}, {}, {});
        for (int y = 0; y < t.height; ++y)
            for (int x = 0; x < t.width; ++x) {
                const std::size_t i = std::size_t(y) * t.width + x;
                EXPECT_NEAR(r.beam[i], beam, 1e-6 * beam) << "plane " << p[0] << "," << p[1] << " at " << x << "," << y;
                // The outer ring's rays leave the map at once: lit even where self-shadowed, which
                // counts in incidence's denominator.
                if (x > 0 && y > 0 && x < t.width - 1 && y < t.height - 1) {
                    EXPECT_NEAR(r.incidence[i], beam / normal, 1e-6 * beam / normal) << x << "," << y;
                }
            }
    }
}

// 19 samples: run_series accumulates its masks in batches, so this crosses two batch
// boundaries and ends in a partial one; a sample without DNI and one below the horizon. Its
// 3000 pixels are worked in chunks of 256, the last one partial. The sums are compared bit
// for bit: they are added in the same order as here.
TEST(Beam, CastShadowsAndNodata) {
    Terrain t = with_voids(fbm(60, 50, 3, 80.0), 1);
    std::vector<SeriesSample> samples;
    for (int k = 0; k < 19; ++k) {
        const double az = 60.0 + 12 * k, alt = k == 18 ? -2.0 : 5.0 + 4 * k;
        SeriesSample s{1e9 + 1800.0 * k, 0.5, 8.0 + 0.5 * k, canonical_light({az, alt, 1.0, 1.0, 1.0, 1.0})};
        s.grid_azimuth_deg = az;
        s.altitude_deg = alt;
        s.dni_wm2 = k == 7 || k == 18 ? 0.0 : 700.0 + 10 * k;
        samples.push_back(s);
    }
    SeriesProducts products;
    products.beam = products.incidence = true;
    const std::vector<double> normals = surface_normals(t.h, t.width, t.height, {0, 0, t.width, t.height}, products.ground);
    std::vector<double> expected(t.h.size(), 0.0), weight(t.h.size(), 0.0);
    std::vector<float> hours(t.h.size(), 0.0f);
    std::size_t shadowed = 0;
    for (const SeriesSample& s : samples) {
        const auto m = shadow_mask(t.h, t.width, t.height, s.light, {});
        double sun[3];
        sun_vector(s.grid_azimuth_deg, s.altitude_deg, sun);
        const double energy = s.dni_wm2 * s.weight_hours;
        for (std::size_t i = 0; i < m.size(); ++i) {
            if (m[i] != kMaskLit) {
                shadowed += m[i] == kMaskShadow;
                continue;
            }
            hours[i] += float(s.weight_hours);
            if (!(energy > 0)) continue;
            const double c = normals[3 * i] * sun[0] + normals[3 * i + 1] * sun[1] + normals[3 * i + 2] * sun[2];
            if (c > 0) expected[i] += energy * c;
            weight[i] += energy;
        }
    }
    EXPECT_GT(shadowed, t.h.size());  // cast shadows matter here
    // The beam loop's two builds (AVX2 where the CPU has it, and the portable one) alike.
    for (const core::Pass0Kernel kernel : {core::Pass0Kernel::Best, core::Pass0Kernel::Portable}) {
        core::set_pass0_kernel(kernel);
        const SeriesResult r = run_series(t.h, t.width, t.height, {0, 0, t.width, t.height}, samples, products, {}, {}, {});
        core::set_pass0_kernel(core::Pass0Kernel::Best);
        for (std::size_t i = 0; i < t.h.size(); ++i) {
            if (std::isnan(t.h[i])) {
                EXPECT_TRUE(std::isnan(r.beam[i]));
                continue;
            }
            EXPECT_EQ(r.beam_sum[i], expected[i]) << i;
            EXPECT_EQ(r.normal_sum[i], weight[i]) << i;
            EXPECT_EQ(r.sunhours[i], hours[i]) << i;
            EXPECT_EQ(r.beam[i], float(expected[i])) << i;
        }
    }
}

TEST(Beam, MeasuredDniSeries) {
    const std::filesystem::path dir = std::filesystem::path(HILLSHADOW_TEST_TMP) / "beam";
    std::filesystem::create_directories(dir);
    const auto write = [&](const std::string& name, const std::string& text) {
        std::ofstream(dir / name) << text;
        return (dir / name).string();
    };
    const DniSeries s = read_dni_csv(write("ok.csv", "time,dni\n2026-06-21T10:00Z,500\n2026-06-21T11:00:00+00:00,700\n"));
    EXPECT_DOUBLE_EQ(s.at(parse_time("2026-06-21T10:30Z").unix_seconds), 600.0);
    EXPECT_DOUBLE_EQ(s.at(parse_time("2026-06-21T11:00Z").unix_seconds), 700.0);
    EXPECT_THROW(s.at(parse_time("2026-06-21T12:00Z").unix_seconds), Error);
    const DniSeries gap = read_dni_csv(write("gap.csv", "time,dni\n2026-06-21T06:00Z,100\n2026-06-21T12:00Z,800\n"));
    EXPECT_THROW(gap.at(parse_time("2026-06-21T09:00Z").unix_seconds), Error);
    const auto message = [&](const std::string& text) {
        try {
            read_dni_csv(write("bad.csv", text));
        } catch (const Error& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_NE(message("time,dni\n2026-06-21T10:00Z,500\n2026-06-21T10:10Z,abc\n").find("bad.csv:3: bad DNI"), std::string::npos);
    EXPECT_NE(message("time,dni\nyesterday,500\n").find("bad.csv:2: bad time"), std::string::npos);
    EXPECT_NE(message("time,dni\n2026-06-21T10:00Z,500,1\n").find("bad.csv:2: expected two fields"), std::string::npos);
    EXPECT_NE(message("time,dni\n2026-06-21T10:00Z,5\n2026-06-21T09:00Z,5\n").find("bad.csv:3: the times must increase"),
              std::string::npos);
    EXPECT_NE(message("time,dni\n2026-06-21T10:00Z,-5\n").find("bad.csv:2: bad DNI"), std::string::npos);
}

}  // namespace
}  // namespace hillshadow::test
