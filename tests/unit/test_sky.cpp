// The sky's light (diffuse.hpp, series products diffuse, reflected, global): ESRA's diffuse
// and the closure written out again here from the papers, the three models' terms, the
// measured series' reading and errors, the horizon band of SkyView, and run_series's sums
// against the per-sample formula on terrain that casts shadows (the circumsolar part only
// where lit).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "hillshadow/diffuse.hpp"
#include "hillshadow/error.hpp"
#include "hillshadow/horizon.hpp"
#include "hillshadow/series.hpp"
#include "hillshadow/shadow.hpp"
#include "terrains.hpp"

namespace hillshadow::test {
namespace {

constexpr double kPi = 3.14159265358979323846;
double sind(double d) { return std::sin(d * kPi / 180); }

/// ESRA's diffuse horizontal irradiance (Rigollier et al. 2000, eqs. as in r.sun's drad).
double esra_diffuse(double h_deg, int doy, double T) {
    const double tn = -0.015843 + 0.030543 * T + 0.0003797 * T * T;
    double a1 = 0.26463 - 0.061581 * T + 0.0031408 * T * T;
    if (a1 * tn < 0.0022) a1 = 0.0022 / tn;
    const double a2 = 2.04020 + 0.018945 * T - 0.011161 * T * T;
    const double a3 = -1.3025 + 0.039231 * T + 0.0085079 * T * T;
    const double g0 = 1367.0 * (1 + 0.03344 * std::cos(2 * kPi * doy / 365.25 - 0.048869));
    return g0 * tn * (a1 + a2 * sind(h_deg) + a3 * sind(h_deg) * sind(h_deg));
}

TEST(Sky, EsraDiffuseMatchesTheEquations) {
    for (double T : {1.5, 3.0, 5.5, 8.0})
        for (double h : {1.0, 10.0, 35.0, 70.0})
            for (int doy : {1, 172, 300}) {
                EsraClearSky m;
                m.linke = T;
                m.elevation_m = 1500;  // no effect on ESRA's diffuse
                EXPECT_NEAR(esra_dhi(h, doy, m), esra_diffuse(h, doy, T), 1e-9 * esra_diffuse(h, doy, T));
                const SkyIrradiance s = esra_clear_sky(h, doy, m);
                EXPECT_DOUBLE_EQ(s.ghi, s.dni * sind(h) + s.dhi);
            }
    // Of the order r.sun gives a clear midday: 80-150 W/m2 diffuse for T_LK 3 at 60 degrees.
    EXPECT_GT(esra_dhi(60, 172, EsraClearSky{}), 80.0);
    EXPECT_LT(esra_dhi(60, 172, EsraClearSky{}), 150.0);
    EXPECT_EQ(esra_dhi(-0.5, 172, EsraClearSky{}), 0.0);
    EXPECT_EQ(esra_clear_sky(0.0, 172, EsraClearSky{}).ghi, 0.0);
}

TEST(Sky, ClosureCompletesTheSeries) {
    PartialIrradiance p;
    p.ghi = 600, p.dhi = 100, p.has_ghi = p.has_dhi = true;
    EXPECT_NEAR(complete_irradiance(p, 30).dni, 500 / sind(30), 1e-9);
    EXPECT_EQ(complete_irradiance(p, 1.5).dni, 0.0);  // zenith beyond 88 degrees: no derived beam
    PartialIrradiance q;
    q.dni = 800, q.dhi = 90, q.has_dni = q.has_dhi = true;
    EXPECT_DOUBLE_EQ(complete_irradiance(q, 40).ghi, 800 * sind(40) + 90);
    PartialIrradiance r;
    r.ghi = 100, r.dni = 900, r.has_ghi = r.has_dni = true;
    EXPECT_EQ(complete_irradiance(r, 20).dhi, 0.0);  // never negative
    PartialIrradiance all = p;
    all.dni = 1, all.has_dni = true;  // inconsistent, but all three are taken as given
    const SkyIrradiance a = complete_irradiance(all, 30);
    EXPECT_EQ(a.ghi, 600); EXPECT_EQ(a.dni, 1); EXPECT_EQ(a.dhi, 100);
    EXPECT_EQ(complete_irradiance(all, 0).ghi, 0.0);
}

TEST(Sky, ModelTerms) {
    const SkyIrradiance sky{700, 650, 120};
    const double g0 = extraterrestrial_normal(172), h = 35;
    const DiffuseTerms iso = diffuse_terms(DiffuseModel::Isotropic, sky, h, g0);
    EXPECT_EQ(iso.isotropic, 120); EXPECT_EQ(iso.circumsolar, 0); EXPECT_EQ(iso.horizon, 0);
    const DiffuseTerms hd = diffuse_terms(DiffuseModel::HayDavies, sky, h, g0);
    EXPECT_DOUBLE_EQ(hd.isotropic, 120 * (1 - 650 / g0));
    EXPECT_DOUBLE_EQ(hd.circumsolar, 120 * (650 / g0) / sind(h));
    // Perez: the clearness eps = ((120 + 650) / 120 + k Z^3) / (1 + k Z^3) lies in bin 6
    // (2.8 .. 4.5): F1 = 1.132 - 1.237 Delta - 0.412 Z, F2 = 0.288 - 0.823 Delta + 0.056 Z.
    const double z = (90 - h) * kPi / 180, kz3 = 1.041 * z * z * z;
    const double eps = ((120.0 + 650.0) / 120.0 + kz3) / (1 + kz3);
    ASSERT_GT(eps, 2.8);
    ASSERT_LT(eps, 4.5);
    const double m = 1 / (sind(h) + 0.50572 * std::pow(h + 6.07995, -1.6364)), delta = 120 * m / g0;
    const double F1 = 1.132 - 1.237 * delta - 0.412 * z, F2 = 0.288 - 0.823 * delta + 0.056 * z;
    const DiffuseTerms pz = diffuse_terms(DiffuseModel::Perez, sky, h, g0);
    EXPECT_NEAR(pz.isotropic, 120 * (1 - F1), 1e-9);
    EXPECT_NEAR(pz.circumsolar, 120 * F1 / sind(h), 1e-9);
    EXPECT_NEAR(pz.horizon, 120 * F2, 1e-9);
    // An overcast sky (no beam): bin 1, no negative F1; no diffuse light: nothing.
    const DiffuseTerms overcast = diffuse_terms(DiffuseModel::Perez, {200, 0, 200}, 20, g0);
    EXPECT_GE(overcast.circumsolar, 0.0);
    const DiffuseTerms none = diffuse_terms(DiffuseModel::Perez, {500, 600, 0}, 40, g0);
    EXPECT_EQ(none.isotropic, 0); EXPECT_EQ(none.circumsolar, 0); EXPECT_EQ(none.horizon, 0);
    EXPECT_EQ(diffuse_terms(DiffuseModel::HayDavies, sky, -1, g0).isotropic, 0.0);  // the sun down
    EXPECT_NEAR(relative_air_mass(30.0), 1.9942928525, 1e-8);  // Kasten and Young 1989 at Z = 60
}

std::string write_file(const std::string& name, const std::string& text) {
    const std::string path = (std::filesystem::temp_directory_path() / name).string();
    std::ofstream(path) << text;
    return path;
}

TEST(Sky, IrradianceSeriesReadsAndRefuses) {
    const std::string ok = write_file("sky_ok.csv",
                                      "# a comment\nstation,TIME,DHI,GHI\nx,2026-06-21T10:00:00Z,100,500\n"
                                      "x,2026-06-21T13:00:00+02:00,150,600\nx,2026-06-21T12:00:00Z,200,700\n");
    const IrradianceSeries s = read_irradiance_csv(ok);
    ASSERT_EQ(s.rows.size(), 3u);
    EXPECT_EQ(s.lines[0], 3);
    EXPECT_TRUE(s.rows[0].has_ghi && s.rows[0].has_dhi && !s.rows[0].has_dni);
    EXPECT_EQ(s.rows[1].dhi, 150.0);  // DHI, GHI in the header's order
    EXPECT_EQ(s.unix_seconds[1] - s.unix_seconds[0], 3600.0);  // 13:00+02:00 is 11:00Z
    const auto message = [](const std::string& path) {
        try {
            read_irradiance_csv(path);
        } catch (const Error& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_NE(message(write_file("sky_order.csv", "time,ghi,dhi\n2026-06-21T10:00:00Z,1,1\n2026-06-21T12:00:00+02:00,1,1\n"))
                  .find("sky_order.csv:3: the times must increase"),
              std::string::npos);
    EXPECT_NE(message(write_file("sky_one.csv", "time,ghi\n2026-06-21T10:00Z,1\n")).find("two or three of ghi, dni, dhi"),
              std::string::npos);
    EXPECT_NE(message(write_file("sky_bad.csv", "time,dni,dhi\n2026-06-21T10:00Z,1,1\n2026-06-21T11:00Z,x,1\n"))
                  .find("sky_bad.csv:3: bad dni 'x'"),
              std::string::npos);
    EXPECT_NE(message(write_file("sky_short.csv", "time,dni,dhi\n2026-06-21T10:00Z,1\n")).find("sky_short.csv:2: expected 3 fields"),
              std::string::npos);
    EXPECT_NE(message(write_file("sky_time.csv", "time,dni,dhi\n2026-06-21 10h,1,1\n")).find("sky_time.csv:2: bad time"),
              std::string::npos);
    const IrradianceSeries gap = read_irradiance_csv(
        write_file("sky_gap.csv", "time,dni,dhi\n2026-06-21T00:00Z,0,0\n2026-06-21T01:00Z,10,20\n2026-06-21T09:00Z,0,0\n"));
    EXPECT_DOUBLE_EQ(gap.at(1782000000.0 + 1800.0).dhi, 10.0);  // 00:30Z: halfway
    try {
        gap.at(1782000000.0 + 5 * 3600.0);
        ADD_FAILURE() << "a gap of 8 hours was interpolated";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("(line 3)"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("(line 4)"), std::string::npos) << e.what();
    }
}

TEST(Sky, HorizonBandOfAPlaneIsItsSine) {
    // A plane falling toward grid azimuth 135: every direction the surface faces looks down it.
    Terrain t = blank("plane", 48, 48);
    const double slope = 25.0, g = std::tan(slope * kPi / 180);
    for (int y = 0; y < t.height; ++y)
        for (int x = 0; x < t.width; ++x) t.at(x, y) = float(-g * (x * std::sin(135 * kPi / 180) - y * std::cos(135 * kPi / 180)));
    SkyViewRequest r;
    r.directions = 24;
    r.ground = {0, 0, 1, 1, 1, 1};
    const SkyView v = sky_view(t.h, t.width, t.height, 0, 0, {0, 0, t.width, t.height}, r, HorizonOptions{});
    const std::vector<float> band = v.horizon_band(), view = v.skyfactor();
    for (int y = 2; y < t.height - 2; ++y)
        for (int x = 2; x < t.width - 2; ++x) {
            const std::size_t i = std::size_t(y) * t.width + x;
            EXPECT_NEAR(band[i], sind(slope), 1e-5) << x << "," << y;
            EXPECT_NEAR(view[i], (1 + std::cos(slope * kPi / 180)) / 2, 1e-5) << x << "," << y;
        }
    Terrain flat = blank("flat", 16, 16);
    const SkyView f = sky_view(flat.h, 16, 16, 0, 0, {0, 0, 16, 16}, r, HorizonOptions{});
    EXPECT_EQ(f.horizon_band()[8 * 16 + 8], 0.0f);
}

TEST(Sky, SeriesSumsEqualThePerSampleFormulaWithCastShadows) {
    Terrain t = with_voids(fbm(50, 40, 7, 60.0), 2);
    std::vector<SeriesSample> samples;
    for (int k = 0; k < 13; ++k) {
        const double az = 70.0 + 15 * k, alt = k == 12 ? -1.0 : 4.0 + 5 * k;
        SeriesSample s{1782000000.0 + 3600.0 * k, 0.5, 6.0 + k, canonical_light({az, alt, 1.0, 1.0, 1.0, 1.0})};
        s.grid_azimuth_deg = az;
        s.altitude_deg = alt;
        s.dni_wm2 = 500.0 + 20 * k;
        samples.push_back(s);
    }
    const std::size_t n = t.h.size();
    SkySurface surface;
    for (std::size_t i = 0; i < n; ++i) {  // any values in range: run_series takes them as given
        surface.sky_view.push_back(float(0.6 + 0.3 * std::sin(0.1 * double(i))));
        surface.horizon_band.push_back(float(0.2 + 0.1 * std::cos(0.07 * double(i))));
    }
    surface.albedo = {0.3f};
    for (DiffuseModel model : {DiffuseModel::Isotropic, DiffuseModel::HayDavies, DiffuseModel::Perez}) {
        SeriesProducts p;
        p.sunhours = p.firstlight = p.lastlight = false;
        p.beam = p.diffuse = p.reflected = p.global = true;
        p.diffuse_model = model;
        p.sky = &surface;
        p.sky_at = [](const SeriesSample& s, double alt, double) {
            return SkyIrradiance{s.dni_wm2 * sind(alt) + 110.0, s.dni_wm2, 110.0};
        };
        const SeriesResult r = run_series(t.h, t.width, t.height, {0, 0, t.width, t.height}, samples, p, {}, {}, {});
        const std::vector<double> normals = surface_normals(t.h, t.width, t.height, {0, 0, t.width, t.height}, p.ground);
        std::vector<double> diffuse(n, 0.0), reflected(n, 0.0);
        std::size_t shadowed_facing = 0;
        for (const SeriesSample& s : samples) {
            if (s.altitude_deg <= 0) continue;
            const auto mask = shadow_mask(t.h, t.width, t.height, s.light, {});
            const SkyIrradiance sky = p.sky_at(s, s.altitude_deg, 0);
            const DiffuseTerms d = diffuse_terms(model, sky, s.altitude_deg, extraterrestrial_normal(172));
            double sun[3];
            sun_vector(s.grid_azimuth_deg, s.altitude_deg, sun);
            for (std::size_t i = 0; i < n; ++i) {
                const double c = normals[3 * i] * sun[0] + normals[3 * i + 1] * sun[1] + normals[3 * i + 2] * sun[2];
                const bool lit = mask[i] == kMaskLit;
                shadowed_facing += !lit && c > 0;
                diffuse[i] += s.weight_hours * sky_diffuse(d, surface.sky_view[i], surface.horizon_band[i], lit ? std::max(c, 0.0) : 0.0);
                reflected[i] += s.weight_hours * 0.3 * (1 - double(surface.sky_view[i])) * sky.ghi;
            }
        }
        EXPECT_GT(shadowed_facing, 100u);  // the circumsolar part is shadowed somewhere
        for (std::size_t i = 0; i < n; ++i) {
            if (std::isnan(t.h[i])) {
                EXPECT_TRUE(std::isnan(r.diffuse[i]) && std::isnan(r.global[i]));
                continue;
            }
            EXPECT_NEAR(r.diffuse[i], diffuse[i], 1e-5 * std::abs(diffuse[i]) + 1e-6) << diffuse_model_name(model) << " " << i;
            EXPECT_NEAR(r.reflected[i], reflected[i], 1e-5 * reflected[i] + 1e-6);
            EXPECT_NEAR(r.global[i], float(r.beam_sum[i] + r.diffuse_sum[i] + r.reflected_sum[i]), 0.0f);
        }
    }
}

}  // namespace
}  // namespace hillshadow::test
