// read_dem on generated variants of a shared DEM (sample types, layouts, compressions, BigTIFF,
// several bands), on generated OpenEXR files, and on broken inputs.
#include <cmath>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <Imath/half.h>
#include <OpenImageIO/imageio.h>

#include "hillshadow/error.hpp"
#include "hillshadow/raster.hpp"
#include "unit/test_io_support.hpp"

namespace hillshadow {
namespace {

namespace fs = std::filesystem;

const char* const kSource = "luxembourg_elev_30as_nodata.tif";  // 95x90 Int16, 3942 nodata cells
constexpr std::size_t kSourceNodata = 3942;

std::string source_path() { return test::shared_dem_dir() + "/" + kSource; }

bool same_heights(const std::vector<float>& a, const std::vector<float>& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (!(a[i] == b[i] || (std::isnan(a[i]) && std::isnan(b[i])))) return false;
    return true;
}

// Runs f and returns the hillshadow::Error message it throws ("" if none).
template <class F>
std::string error_of(F&& f) {
    try {
        f();
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}

class GdalVariants : public ::testing::Test {
protected:
    void SetUp() override {
        if (test::shared_dem_dir().empty()) GTEST_SKIP() << "shared DEM folder absent";
        HILLSHADOW_NEED_TOOLS(test::have_program("gdal_translate"), "gdal_translate");
        dir_ = test::scratch_dir_for_this_test();
        original_ = read_dem(source_path());
    }
    std::string translate(const std::string& name, const std::string& args) {
        const std::string out = dir_ + "/" + name + ".tif";
        EXPECT_TRUE(test::gdal_translate(args, source_path(), out)) << args;
        return out;
    }
    std::string dir_;
    Dem original_;
};

struct Variant {
    const char* name;
    const char* gdal_args;
    const char* sample_type;
};

TEST_F(GdalVariants, EverySampleTypeLayoutAndCompressionReadsTheSameHeights) {
    // Unsigned copies clamp the -32768 voids to 0, which then is the declared nodata value.
    const Variant variants[] = {
        {"int32", "-ot Int32", "int32"},
        {"uint32", "-ot UInt32 -a_nodata 0", "uint32"},
        {"uint16", "-ot UInt16 -a_nodata 0", "uint16"},
        {"float32", "-ot Float32", "float32"},
        {"float64", "-ot Float64", "float64"},
        {"tiled", "-co TILED=YES -co BLOCKXSIZE=32 -co BLOCKYSIZE=16", "int16"},
        {"lzw", "-co COMPRESS=LZW -co PREDICTOR=2", "int16"},
        {"packbits", "-co COMPRESS=PACKBITS", "int16"},
        {"deflate_fp", "-ot Float32 -co COMPRESS=DEFLATE -co PREDICTOR=3", "float32"},
        {"bigtiff", "-co BIGTIFF=YES", "int16"},
        {"bigtiff_tiled_lzw_f64", "-ot Float64 -co BIGTIFF=YES -co TILED=YES -co COMPRESS=LZW", "float64"},
        // OpenImageIO 2.4 reads tiled Float64 as zeros; these go through libtiff instead.
        {"tiled_f64", "-ot Float64 -co TILED=YES", "float64"},
        {"tiled_f64_16_pred3", "-ot Float64 -co TILED=YES -co BLOCKXSIZE=16 -co BLOCKYSIZE=16 "
                               "-co COMPRESS=DEFLATE -co PREDICTOR=3", "float64"},
        // The floating-point predictor is undone by our code, not libtiff's (see also
        // FloatingPointPredictorInBigEndianFilesReadsAsGdalDoes).
        {"f32_pred3_zstd_tiled", "-ot Float32 -co COMPRESS=ZSTD -co PREDICTOR=3 -co TILED=YES", "float32"},
        {"half_pred3", "-ot Float32 -co NBITS=16 -co COMPRESS=DEFLATE -co PREDICTOR=3", "half"},
        {"half_big_endian", "-ot Float32 -co NBITS=16 -co ENDIANNESS=BIG", "half"},
        {"int16_big_endian_pred2", "-co ENDIANNESS=BIG -co COMPRESS=LZW -co PREDICTOR=2", "int16"},
        {"int32_zstd_pred2_tiled", "-ot Int32 -co COMPRESS=ZSTD -co PREDICTOR=2 -co TILED=YES", "int32"},
        {"float32_lzma", "-ot Float32 -co COMPRESS=LZMA", "float32"},
        // Bit-packed unsigned samples keep their values (GDAL's NBITS); the voids clamp to 0.
        {"uint12", "-ot UInt16 -a_nodata 0 -co NBITS=12", "uint16"},
        {"uint12_tiled_deflate", "-ot UInt16 -a_nodata 0 -co NBITS=12 -co TILED=YES -co COMPRESS=DEFLATE", "uint16"},
        {"uint20_pixel_interleaved", "-ot UInt32 -a_nodata 0 -co NBITS=20", "uint32"},
    };
    for (const Variant& v : variants) {
        SCOPED_TRACE(v.name);
        const Dem dem = read_dem(translate(v.name, v.gdal_args));
        EXPECT_EQ(dem.sample_type, v.sample_type);
        EXPECT_EQ(dem.nodata_count, kSourceNodata);
        EXPECT_TRUE(same_heights(dem.heights, original_.heights));
        EXPECT_EQ(dem.georef.geotransform, original_.georef.geotransform);
        EXPECT_EQ(dem.georef.epsg, 4326);
    }
}

TEST_F(GdalVariants, NanNodataIsCountedOnce) {
    const Dem dem = read_dem(translate("nan", "-ot Float32 -a_nodata nan"));
    ASSERT_TRUE(dem.nodata.has_value());
    EXPECT_TRUE(std::isnan(*dem.nodata));
    EXPECT_EQ(dem.nodata_count, 0u);  // the -32768 cells are ordinary values now
}

TEST_F(GdalVariants, SeveralBandsNeedABand) {
    const std::string path = translate("three", "-b 1 -b 1 -b 1");
    EXPECT_EQ(error_of([&] { read_dem(path); }), path + ": has 3 bands; choose one with --band N");
    const Dem second = read_dem(path, "2");
    EXPECT_EQ(second.channel, "2");
    EXPECT_EQ(second.nodata_count, kSourceNodata);
    EXPECT_TRUE(same_heights(second.heights, original_.heights));
    EXPECT_EQ(error_of([&] { read_dem(path, "4"); }), path + ": no band '4' (available: 1 to 3)");
    EXPECT_EQ(error_of([&] { read_dem(path, "0"); }), path + ": no band '0' (available: 1 to 3)");
    EXPECT_EQ(error_of([&] { read_dem(path, "Y"); }), path + ": no band 'Y' (available: 1 to 3)");
}

TEST_F(GdalVariants, BandOfATiledFloat64FileInEitherInterleave) {
    for (const char* interleave : {"PIXEL", "BAND"}) {
        SCOPED_TRACE(interleave);
        const std::string path = translate(std::string("f64_") + interleave,
                                           std::string("-b 1 -b 1 -ot Float64 -co TILED=YES -co BLOCKXSIZE=32 "
                                                       "-co BLOCKYSIZE=32 -co INTERLEAVE=") + interleave);
        const Dem second = read_dem(path, "2");
        EXPECT_EQ(second.nodata_count, kSourceNodata);
        EXPECT_TRUE(same_heights(second.heights, original_.heights));
    }
}

TEST_F(GdalVariants, FloatingPointPredictorWithSeveralBandsInEitherInterleave) {
    for (const char* interleave : {"PIXEL", "BAND"}) {
        SCOPED_TRACE(interleave);
        const std::string path = translate(std::string("pred3_") + interleave,
                                           std::string("-b 1 -b 1 -b 1 -ot Float32 -co COMPRESS=DEFLATE "
                                                       "-co PREDICTOR=3 -co INTERLEAVE=") + interleave);
        for (const char* band : {"1", "3"}) {
            const Dem dem = read_dem(path, band);
            EXPECT_EQ(dem.nodata_count, kSourceNodata) << band;
            EXPECT_TRUE(same_heights(dem.heights, original_.heights)) << band;
        }
    }
}

// GDAL 3.6 with libtiff 4.5 writes big-endian Predictor=3 files whose samples it then reads
// byte-swapped (1.2e-38 for 483 m); whatever the file holds, read_dem must decode it exactly as
// libtiff's own predictor does, i.e. as GDAL reads it.
TEST_F(GdalVariants, FloatingPointPredictorInBigEndianFilesReadsAsGdalDoes) {
    const Variant variants[] = {
        {"f32_pred3_be", "-ot Float32 -co COMPRESS=DEFLATE -co PREDICTOR=3 -co ENDIANNESS=BIG", "float32"},
        {"f64_pred3_be_tiled", "-ot Float64 -co COMPRESS=LZW -co PREDICTOR=3 -co ENDIANNESS=BIG "
                               "-co TILED=YES -co BLOCKXSIZE=32 -co BLOCKYSIZE=32", "float64"},
        {"half_pred3_be", "-ot Float32 -co NBITS=16 -co COMPRESS=DEFLATE -co PREDICTOR=3 -co ENDIANNESS=BIG", "half"},
    };
    for (const Variant& v : variants) {
        SCOPED_TRACE(v.name);
        const std::string path = translate(v.name, v.gdal_args);
        const std::string decoded = dir_ + "/" + v.name + "_by_gdal.tif";
        ASSERT_TRUE(test::gdal_translate("-ot Float64", path, decoded));
        const Dem dem = read_dem(path);
        EXPECT_EQ(dem.sample_type, v.sample_type);
        EXPECT_TRUE(same_heights(dem.heights, read_dem(decoded).heights));
    }
}

TEST_F(GdalVariants, PackedSamplesInSeveralBands) {
    const std::string path = translate("uint12_two_bands", "-b 1 -b 1 -ot UInt16 -a_nodata 0 -co NBITS=12");
    const Dem first = read_dem(path, "1");
    const Dem second = read_dem(path, "2");
    EXPECT_EQ(second.nodata_count, kSourceNodata);
    EXPECT_TRUE(same_heights(first.heights, original_.heights));
    EXPECT_TRUE(same_heights(second.heights, original_.heights));
}

TEST_F(GdalVariants, UnsupportedSampleTypesAreNamed) {
    const std::string bytes = translate("uint8", "-ot Byte -scale");
    EXPECT_EQ(error_of([&] { read_dem(bytes); }),
              bytes + ": unsupported sample type uint8 (expected Int16, UInt16, Int32, UInt32, Float32, "
                      "Float64 or half)");
    const std::string complex = translate("cint16", "-ot CInt16");
    EXPECT_EQ(error_of([&] { read_dem(complex); }).rfind(complex + ": unsupported sample type complex int16", 0), 0u);
}

TEST_F(GdalVariants, TruncatedTiffIsOneErrorLineAndNothingOnStderr) {
    const std::string stripped = translate("deflate", "-co COMPRESS=DEFLATE");
    const std::string tiled = translate("tiled", "-co TILED=YES -co BLOCKXSIZE=16 -co BLOCKYSIZE=16");
    const std::string tiled64 = translate("tiled64", "-ot Float64 -co TILED=YES -co BLOCKXSIZE=16 -co BLOCKYSIZE=16");
    const std::string pred3 = translate("pred3", "-ot Float32 -co COMPRESS=DEFLATE -co PREDICTOR=3");
    const std::string raw = translate("raw", "-ot Float32");
    for (const std::string& full : {stripped, tiled, tiled64, pred3, raw}) {
        const std::string cut = full + ".cut.tif";
        fs::copy_file(full, cut);
        fs::resize_file(cut, fs::file_size(full) * 2 / 3);
        ::testing::internal::CaptureStderr();
        const std::string message = error_of([&] { read_dem(cut); });
        const std::string stderr_text = ::testing::internal::GetCapturedStderr();
        // libtiff's own reason follows, e.g. "TIFFFillStrip: Read error on strip 40; got ...".
        const std::string prefix = cut + ": cannot read the pixels (truncated or corrupt file?): ";
        EXPECT_EQ(message.rfind(prefix, 0), 0u) << message;
        EXPECT_GT(message.size(), prefix.size()) << message;
        EXPECT_EQ(message.find('\n'), std::string::npos) << message;
        EXPECT_EQ(stderr_text, "");
    }
}

TEST(ReadDemErrors, MissingFile) {
    const std::string path = test::scratch_dir("missing") + "/nope.tif";
    EXPECT_EQ(error_of([&] { read_dem(path); }), path + ": no such file");
}

TEST(ReadDemErrors, DirectoryTextAndEmptyFiles) {
    const std::string dir = test::scratch_dir("not_rasters");
    EXPECT_EQ(error_of([&] { read_dem(dir); }), dir + ": is a directory, not a raster");
    for (const char* name : {"notes.txt", "notes.tif", "empty.tif"}) {
        const std::string path = dir + "/" + name;
        std::ofstream(path) << (std::string(name) == "empty.tif" ? "" : "elevation,x,y\n1,2,3\n");
        ::testing::internal::CaptureStderr();
        const std::string message = error_of([&] { read_dem(path); });
        EXPECT_EQ(::testing::internal::GetCapturedStderr(), "") << name;
        EXPECT_EQ(message.rfind(path + ": ", 0), 0u) << message;
        EXPECT_NE(message.find("raster"), std::string::npos) << message;
        EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    }
}

// A small OpenEXR file written through OpenImageIO.
void write_exr(const std::string& path, const std::vector<std::string>& channels, OIIO::TypeDesc type,
               const std::vector<float>& interleaved, int width, int height) {
    OIIO::ImageSpec spec(width, height, int(channels.size()), type);
    spec.channelnames = channels;
    spec.alpha_channel = -1;
    auto out = OIIO::ImageOutput::create("openexr");
    ASSERT_TRUE(out && out->open(path, spec)) << OIIO::geterror();
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, interleaved.data()));
    ASSERT_TRUE(out->close());
}

TEST(ReadDemExr, HalfChannelIsExact) {
    const std::string path = test::scratch_dir("half_exr") + "/half.exr";
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const std::vector<float> heights = {0.0f, 1.5f, -2.25f, 1024.0f, nan, 65504.0f};  // all exact in half
    write_exr(path, {"Y"}, OIIO::TypeDesc::HALF, heights, 3, 2);
    const Dem dem = read_dem(path);
    EXPECT_EQ(dem.sample_type, "half");
    EXPECT_EQ(dem.channel, "Y");
    EXPECT_EQ(dem.format, "openexr");
    EXPECT_EQ(dem.nodata_count, 1u);
    EXPECT_TRUE(same_heights(dem.heights, heights));
}

TEST(ReadDemExr, ChannelsAreChosenByNameOrNumber) {
    const std::string path = test::scratch_dir("multi_exr") + "/multi.exr";
    // Pixel-interleaved: channel "elevation" holds 10+i, "slope" holds 20+i.
    std::vector<float> data;
    for (int i = 0; i < 4; ++i) data.insert(data.end(), {10.0f + i, 20.0f + i});
    write_exr(path, {"elevation", "slope"}, OIIO::TypeDesc::FLOAT, data, 2, 2);

    const std::string ambiguous = error_of([&] { read_dem(path); });
    EXPECT_EQ(ambiguous.rfind(path + ": has 2 channels (", 0), 0u) << ambiguous;
    EXPECT_NE(ambiguous.find("--band"), std::string::npos) << ambiguous;

    const Dem slope = read_dem(path, "slope");
    EXPECT_EQ(slope.channel, "slope");
    EXPECT_EQ(slope.heights, (std::vector<float>{20, 21, 22, 23}));
    const Dem elevation = read_dem(path, "elevation");
    EXPECT_EQ(elevation.heights, (std::vector<float>{10, 11, 12, 13}));
    // A number picks the channel in file order and reports its name.
    const Dem first = read_dem(path, "1");
    EXPECT_TRUE(first.channel == "elevation" || first.channel == "slope");

    const std::string unknown = error_of([&] { read_dem(path, "height"); });
    EXPECT_EQ(unknown.rfind(path + ": no channel 'height' (available: ", 0), 0u) << unknown;
    EXPECT_NE(unknown.find("elevation"), std::string::npos) << unknown;
    EXPECT_NE(unknown.find("slope"), std::string::npos) << unknown;
}

// Channels of different types: each is read from its own byte offset in the pixel ("slope"
// after a float and a half: 6 bytes in, not aligned to its type), in scanline and tiled files
// (tiles of 16 x 2: the last row of tiles is cut by the image's edge). 4096 x 301 pixels of
// 10 bytes are read in three bands of rows (read_native_channel's 4 MiB), the last one short.
TEST(ReadDemExr, ChannelsOfMixedTypes) {
    const int width = 4096, height = 301;
    std::vector<float> data;
    for (int i = 0; i < width * height; ++i) data.insert(data.end(), {1000.25f + i, 0.5f * (i % 64), 20.125f + i});
    const auto channel = [&](int c) {
        std::vector<float> v;
        for (int i = 0; i < width * height; ++i) v.push_back(data[std::size_t(3 * i + c)]);
        return v;
    };
    for (const bool tiled : {false, true}) {
        const std::string path = test::scratch_dir("mixed_exr") + (tiled ? "/tiled.exr" : "/scanlines.exr");
        OIIO::ImageSpec spec(width, height, 3, OIIO::TypeDesc::FLOAT);
        spec.channelnames = {"elevation", "quality", "slope"};
        spec.channelformats = {OIIO::TypeDesc::FLOAT, OIIO::TypeDesc::HALF, OIIO::TypeDesc::FLOAT};
        spec.alpha_channel = -1;
        if (tiled) spec.tile_width = 16, spec.tile_height = 2;
        auto out = OIIO::ImageOutput::create("openexr");
        ASSERT_TRUE(out && out->open(path, spec)) << OIIO::geterror();
        ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, data.data()));
        ASSERT_TRUE(out->close());

        const Dem slope = read_dem(path, "slope");
        EXPECT_EQ(slope.sample_type, "float32");
        EXPECT_EQ(slope.heights, channel(2)) << path;
        const Dem quality = read_dem(path, "quality");
        EXPECT_EQ(quality.sample_type, "half");
        EXPECT_EQ(quality.heights, channel(1)) << path;
        EXPECT_EQ(read_dem(path, "elevation").heights, channel(0)) << path;
    }
}

}  // namespace
}  // namespace hillshadow
