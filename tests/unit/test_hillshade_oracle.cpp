#include "unit/test_hillshade_oracle.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>

#include <sys/wait.h>

namespace hillshadow::test {

namespace fs = std::filesystem;

bool have_gdaldem() {
    static const bool have = shell("command -v gdaldem >/dev/null 2>&1 && command -v gdal_translate >/dev/null 2>&1")
                                 .has_value();
    return have;
}

std::string hillshade_scratch(const std::string& name) {
    const fs::path dir = fs::path(HILLSHADOW_TEST_TMP) / "hillshade" / name;
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir.string();
}

namespace {

std::string number(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return buf;
}

const char* mode_name(ShadingMode m) {
    switch (m) {
        case ShadingMode::Plain: return "plain";
        case ShadingMode::Combined: return "combined";
        case ShadingMode::Multidirectional: return "multidirectional";
        case ShadingMode::Igor: return "igor";
    }
    return "?";
}

std::vector<std::uint8_t> read_bytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::runtime_error("cannot read " + path);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace

std::string gdaldem_flags(const HillshadeParams& p) {
    std::string f = p.alg == ShadingAlgorithm::ZevenbergenThorne ? "-alg ZevenbergenThorne" : "-alg Horn";
    if (p.mode != ShadingMode::Plain) f += std::string(" -") + mode_name(p.mode);
    if (p.mode != ShadingMode::Multidirectional) f += " -az " + number(p.azimuth_deg);
    if (p.mode != ShadingMode::Igor) f += " -alt " + number(p.altitude_deg);
    f += " -z " + number(p.z_factor) + " -s " + number(p.scale);
    if (p.compute_edges) f += " -compute_edges";
    return f;
}

std::string label(const HillshadeParams& p) {
    std::ostringstream os;
    os << (p.alg == ShadingAlgorithm::Horn ? "Horn " : "ZT ") << mode_name(p.mode)
       << (p.compute_edges ? " edges" : "") << " az=" << p.azimuth_deg << " alt=" << p.altitude_deg
       << " z=" << p.z_factor << " s=" << p.scale;
    return os.str();
}

std::vector<std::uint8_t> run_gdaldem(const std::string& dem_path, const HillshadeParams& p,
                                      const std::string& scratch, int width, int height) {
    const std::string out = scratch + "/gdaldem.bin";
    fs::remove(out);
    const std::string cmd = "gdaldem hillshade -q -of ENVI " + gdaldem_flags(p) + " " + shell_quoted(dem_path) +
                            " " + shell_quoted(out) + " 2>&1";
    if (!shell(cmd)) throw std::runtime_error("gdaldem failed: " + cmd);
    std::vector<std::uint8_t> bytes = read_bytes(out);
    // GDAL pads a 1x1 ENVI raster to 2 bytes; the image is the first width*height.
    const std::size_t n = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
    if (bytes.size() < n)
        throw std::runtime_error("gdaldem output has " + std::to_string(bytes.size()) + " bytes: " + cmd);
    bytes.resize(n);
    return bytes;
}

HillshadeParams params_for(const Dem& dem) {
    HillshadeParams p;
    const std::array<double, 6> gt = dem.georef.geotransform.value_or(std::array<double, 6>{0, 1, 0, 0, 0, 1});
    p.ewres = gt[1];
    p.nsres = gt[5];
    return p;
}

std::vector<HillshadeParams> all_combinations(const HillshadeParams& base) {
    std::vector<HillshadeParams> out;
    for (auto alg : {ShadingAlgorithm::Horn, ShadingAlgorithm::ZevenbergenThorne})
        for (auto mode : {ShadingMode::Plain, ShadingMode::Combined, ShadingMode::Multidirectional, ShadingMode::Igor})
            for (bool edges : {false, true}) {
                HillshadeParams p = base;
                p.alg = alg, p.mode = mode, p.compute_edges = edges;
                out.push_back(p);
            }
    return out;
}

std::vector<char> around(const std::vector<char>& file_nan, int width, int height) {
    std::vector<char> out(file_nan.size(), 0);
    if (file_nan.empty()) return out;
    for (int r = 0; r < height; ++r)
        for (int c = 0; c < width; ++c) {
            if (!file_nan[static_cast<std::size_t>(r) * width + c]) continue;
            for (int rr = std::max(r - 1, 0); rr <= std::min(r + 1, height - 1); ++rr)
                for (int cc = std::max(c - 1, 0); cc <= std::min(c + 1, width - 1); ++cc)
                    out[static_cast<std::size_t>(rr) * width + cc] = 1;
        }
    return out;
}

std::vector<char> undeclared_nan_cells(const std::string& dem_path, const Dem& dem, const std::string& scratch) {
    const bool floating = dem.sample_type == "float32" || dem.sample_type == "float64";
    if (!floating || dem.nodata_count == 0) return {};
    std::vector<char> out(dem.pixel_count(), 0);
    if (!dem.nodata) {  // nothing declared: every NaN is a NaN in the file
        for (std::size_t i = 0; i < out.size(); ++i) out[i] = std::isnan(dem.heights[i]);
        return out;
    }
    if (std::isnan(*dem.nodata)) return {};  // NaN declared: gdaldem treats NaNs as nodata too
    // Read the file again without its nodata declaration: the NaNs left are the file's own.
    const std::string copy = scratch + "/no_nodata.tif";
    if (!shell("gdal_translate -q -a_nodata none " + shell_quoted(dem_path) + " " + shell_quoted(copy)))
        throw std::runtime_error("gdal_translate failed on " + dem_path);
    const Dem raw = read_dem(copy);
    bool any = false;
    for (std::size_t i = 0; i < out.size(); ++i) any |= (out[i] = std::isnan(raw.heights[i])) != 0;
    return any ? out : std::vector<char>{};
}

Match compare(const std::vector<std::uint8_t>& ours, const std::vector<std::uint8_t>& gdaldem, int width,
              const std::vector<char>& skip) {
    Match m;
    std::ostringstream first;
    for (std::size_t i = 0; i < ours.size(); ++i) {
        const int diff = std::abs(int(ours[i]) - int(gdaldem[i]));
        if (!skip.empty() && skip[i]) {
            ++m.excluded;
            m.excluded_differing += diff != 0;
            continue;
        }
        ++m.compared;
        if (diff == 0) {
            ++m.identical;
            continue;
        }
        if (m.compared - m.identical <= 5)
            first << " (col " << i % width << ", row " << i / width << ": " << int(ours[i]) << " vs gdaldem "
                  << int(gdaldem[i]) << ")";
        m.max_diff = std::max(m.max_diff, diff);
    }
    m.first = first.str();
    return m;
}

void expect_gdaldem_match(const Match& m, const std::string& what) {
    std::printf("[hillshade-match] %s: %zu px, identical %.4f %%, max diff %d, excluded %zu (%zu differ)\n",
                what.c_str(), m.compared, 100.0 * m.identical_fraction(), m.max_diff, m.excluded,
                m.excluded_differing);
    EXPECT_LE(m.max_diff, 1) << what << m.first;
    EXPECT_GE(m.identical_fraction(), 0.999) << what << m.first;
}

}  // namespace hillshadow::test
