// io::probe_tiff (the placement of a --context tile without libtiff) against libtiff and
// libgeotiff on the same files: classic TIFF and BigTIFF, both byte orders, strips and tiles,
// geographic and projected; and nullopt, never a guess, for what it does not read.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "io/geotiff_georef.hpp"
#include "io/tiff_probe.hpp"
#include "io/tiff_reader.hpp"
#include "unit/test_shell.hpp"

namespace hillshadow::test {
namespace {

const std::string kSample = std::string(HILLSHADOW_SOURCE_DIR) + "/tests/data/jacksboro_fault_3as.tif";

/// The probe's size and tags equal libtiff's and libgeotiff's reading of the file.
void expect_probe_matches_libtiff(const std::string& path) {
    const auto probe = io::probe_tiff(path);
    ASSERT_TRUE(probe) << path;
    const io::TiffRaster t = io::open_tiff_raster(path, "");
    EXPECT_EQ(probe->width, std::uint64_t(t.header.width)) << path;
    EXPECT_EQ(probe->height, std::uint64_t(t.header.height)) << path;
    const GeoTiffTags& tags = t.header.georef.tags;
    EXPECT_EQ(probe->tags.key_directory, tags.key_directory) << path;
    EXPECT_EQ(probe->tags.double_params, tags.double_params) << path;
    EXPECT_EQ(probe->tags.ascii_params, tags.ascii_params) << path;
    EXPECT_EQ(probe->tags.pixel_scale, tags.pixel_scale) << path;
    EXPECT_EQ(probe->tags.tiepoints, tags.tiepoints) << path;
    EXPECT_EQ(probe->tags.transformation, tags.transformation) << path;
    EXPECT_TRUE(probe->tags.same_geokeys(tags)) << path;
}

TEST(TiffProbe, MatchesLibtiffOnEveryLayout) {
    const auto dir = std::filesystem::temp_directory_path() / "hillshadow_probe";
    std::filesystem::create_directories(dir);
    expect_probe_matches_libtiff(kSample);
    const std::pair<const char*, const char*> variants[] = {
        {"big_endian.tif", "-co ENDIANNESS=BIG"},
        {"bigtiff.tif", "-co BIGTIFF=YES"},
        {"bigtiff_be_tiled.tif", "-co BIGTIFF=YES -co ENDIANNESS=BIG -co TILED=YES -co BLOCKXSIZE=64 -co BLOCKYSIZE=64"},
        {"utm.tif", "-a_srs EPSG:32616 -a_ullr 740000 4060000 772000 4030000"},
        {"float64.tif", "-ot Float64 -co COMPRESS=DEFLATE"},
    };
    for (const auto& [name, options] : variants) {
        const std::string path = (dir / name).string();
        ASSERT_TRUE(run_shell("gdal_translate -q " + std::string(options) + " " + shell_quote(kSample) + " " +
                              shell_quote(path)))
            << name;
        expect_probe_matches_libtiff(path);
    }
}

TEST(TiffProbe, RefusesWhatItDoesNotRead) {
    const auto dir = std::filesystem::temp_directory_path() / "hillshadow_probe";
    std::filesystem::create_directories(dir);
    const auto write = [&](const char* name, const std::string& bytes) {
        const std::string path = (dir / name).string();
        std::ofstream(path, std::ios::binary) << bytes;
        return path;
    };
    EXPECT_FALSE(io::probe_tiff(write("text.tif", "not a tiff at all")));
    EXPECT_FALSE(io::probe_tiff(write("short.tif", "II")));
    EXPECT_FALSE(io::probe_tiff(write("bad_ifd.tif", std::string("II*\0\xff\xff\xff\x7f", 8))));  // IFD past the end
    EXPECT_FALSE(io::probe_tiff((dir / "missing.tif").string()));
}

}  // namespace
}  // namespace hillshadow::test
