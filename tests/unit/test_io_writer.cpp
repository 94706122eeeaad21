// write_raster: formats, creation options (checked with `gdalinfo -json`), band descriptions,
// nodata, atomicity; resolve_output_format, validate_creation_options, check_output_writable.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>

#include <gtest/gtest.h>
#include <OpenImageIO/imageio.h>

#include "hillshadow/error.hpp"
#include "hillshadow/io.hpp"
#include "hillshadow/raster.hpp"
#include "unit/test_io_support.hpp"

namespace hillshadow {
namespace {

namespace fs = std::filesystem;

// A width x height ramp, UInt8 (i % 251) or Float32 (i * 0.5), with `bands` bands.
OutputRaster ramp(int width, int height, SampleType type, int bands = 1) {
    OutputRaster r;
    r.width = width;
    r.height = height;
    r.type = type;
    const std::size_t n = std::size_t(width) * height;
    for (int b = 0; b < bands; ++b) {
        if (type == SampleType::UInt8) {
            auto& band = r.bands_u8.emplace_back(n);
            for (std::size_t i = 0; i < n; ++i) band[i] = std::uint8_t((i + b) % 251);
        } else {
            auto& band = r.bands_f32.emplace_back(n);
            for (std::size_t i = 0; i < n; ++i) band[i] = float(i) * 0.5f + float(b);
        }
    }
    return r;
}

WriteOptions with_options(std::vector<std::string> creation_options, std::string format = "") {
    WriteOptions options;
    options.format = std::move(format);
    options.creation_options = std::move(creation_options);
    return options;
}

// Reads every channel of an image as floats through OpenImageIO (UInt8 kept as 0..255).
std::vector<float> read_back(const std::string& path, int channel) {
    auto in = OIIO::ImageInput::open(path);
    if (!in) return {};
    const auto& spec = in->spec();
    const std::size_t n = std::size_t(spec.width) * spec.height;
    std::vector<float> values(n);
    if (spec.format == OIIO::TypeDesc::UINT8) {
        std::vector<unsigned char> raw(n);
        in->read_image(0, 0, channel, channel + 1, OIIO::TypeDesc::UINT8, raw.data());
        std::copy(raw.begin(), raw.end(), values.begin());
    } else {
        in->read_image(0, 0, channel, channel + 1, OIIO::TypeDesc::FLOAT, values.data());
    }
    return values;
}

bool same_heights(const std::vector<float>& a, const std::vector<float>& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (!(a[i] == b[i] || (std::isnan(a[i]) && std::isnan(b[i])))) return false;
    return true;
}

std::vector<float> as_floats(const std::vector<std::uint8_t>& v) { return {v.begin(), v.end()}; }

template <class F>
std::string usage_error_of(F&& f) {
    try {
        f();
    } catch (const UsageError& e) {
        return e.what();
    } catch (const Error& e) {
        return std::string("(not a UsageError) ") + e.what();
    }
    return "";
}

class Writer : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = test::scratch_dir_for_this_test();
    }
    void require_gdalinfo() {
        HILLSHADOW_NEED_TOOLS(test::have_program("gdalinfo"), "gdalinfo");
    }
    std::string dir_;
};

TEST_F(Writer, DefaultGeoTiffIsDeflateStrips) {
    require_gdalinfo();
    const std::string path = dir_ + "/default.tif";
    write_raster(path, ramp(300, 700, SampleType::UInt8), {}, {});
    const auto info = test::gdalinfo(path);
    EXPECT_EQ(info["metadata"]["IMAGE_STRUCTURE"]["COMPRESSION"].string, "DEFLATE");
    EXPECT_EQ(info["bands"][0]["block"][0].number, 300.0);
    EXPECT_EQ(info["bands"][0]["block"][1].number, 218.0);  // 64 KiB strips: 65536 / 300 rows
    EXPECT_EQ(test::files_in(dir_), std::vector<std::string>{"default.tif"});
}

// The default DEFLATE level is 2 for Byte rasters and 1 for Float32 (creation_options.hpp):
// a default file is the same file as the one written at that level, and not the other's.
TEST_F(Writer, DefaultDeflateLevelFollowsTheSampleType) {
    const auto bytes_of = [](const std::string& path) {
        std::ifstream in(path, std::ios::binary);
        return std::string(std::istreambuf_iterator<char>(in), {});
    };
    // Long runs of one value with short breaks, like a mask: the levels compress it differently.
    std::vector<std::uint8_t> mask(512 * 512);
    for (std::size_t i = 0; i < mask.size(); ++i) mask[i] = std::uint8_t((i / 37 + i / 1500) % 5 == 0);
    std::vector<float> ramp_values(mask.begin(), mask.end());
    for (std::size_t i = 0; i < ramp_values.size(); ++i) ramp_values[i] += float(i % 513) * 0.37f;
    const OutputRaster byte = OutputRaster::byte_band(512, 512, mask, 255);
    const OutputRaster real = OutputRaster::floats(512, 512, ramp_values);
    const auto write = [&](const std::string& name, const OutputRaster& r, std::vector<std::string> options) {
        WriteOptions w;
        w.creation_options = std::move(options);
        write_raster(dir_ + "/" + name, r, {}, w);
        return bytes_of(dir_ + "/" + name);
    };
    const std::string byte_default = write("b.tif", byte, {});
    EXPECT_EQ(byte_default, write("b2.tif", byte, {"ZLEVEL=2"}));
    EXPECT_NE(byte_default, write("b1.tif", byte, {"ZLEVEL=1"}));
    const std::string real_default = write("f.tif", real, {});
    EXPECT_EQ(real_default, write("f1.tif", real, {"ZLEVEL=1"}));
    EXPECT_NE(real_default, write("f2.tif", real, {"ZLEVEL=2"}));
}

// Noise that DEFLATE barely shrinks is stored by the default output (geotiff_writer.cpp,
// store_noise): the file stays DEFLATE, a little larger than the raw samples, and GDAL decodes
// every sample; the strips of a compressible raster are still compressed, and an explicit
// ZLEVEL compresses the noise too.
TEST_F(Writer, DefaultOutputStoresStripsThatDeflateWouldNotShrink) {
    require_gdalinfo();
    const int width = 1000, height = 300;
    std::vector<float> noise(std::size_t(width) * height);
    std::uint32_t x = 12345;
    for (float& v : noise) {
        x = x * 1664525u + 1013904223u;  // noise in the mantissas: DEFLATE saves 12 %, the exponents
        v = 1000.0f + float(x >> 8) * 1e-4f;
    }
    const std::uintmax_t raw = noise.size() * sizeof(float);
    const std::string stored = dir_ + "/noise.tif", packed = dir_ + "/noise_z1.tif";
    write_raster(stored, OutputRaster::floats(width, height, noise), {}, {});
    write_raster(packed, OutputRaster::floats(width, height, noise), {}, with_options({"ZLEVEL=1"}));
    EXPECT_EQ(test::gdalinfo(stored)["metadata"]["IMAGE_STRUCTURE"]["COMPRESSION"].string, "DEFLATE");
    EXPECT_GT(fs::file_size(stored), raw);
    EXPECT_LT(fs::file_size(stored), raw + raw / 100);
    EXPECT_LT(fs::file_size(packed), raw);
    ASSERT_TRUE(test::gdal_translate("-of ENVI", stored, dir_ + "/noise.raw"));
    std::ifstream in(dir_ + "/noise.raw", std::ios::binary);
    std::vector<float> decoded(noise.size());
    in.read(reinterpret_cast<char*>(decoded.data()), std::streamsize(raw));
    EXPECT_TRUE(in && same_heights(decoded, noise));
    const std::string ramp_path = dir_ + "/ramp.tif";
    write_raster(ramp_path, ramp(width, height, SampleType::Float32), {}, {});
    EXPECT_LT(fs::file_size(ramp_path), raw - raw / 8);
}

TEST_F(Writer, CreationOptionsReachTheFile) {
    require_gdalinfo();
    struct Case {
        const char* name;
        std::vector<std::string> options;
        SampleType type;
        const char* compression;  // "" = none
        const char* predictor;    // "" = none
        int block_x, block_y;
    };
    const Case cases[] = {
        {"tiled_lzw", {"TILED=YES", "BLOCKXSIZE=64", "BLOCKYSIZE=32", "COMPRESS=LZW", "PREDICTOR=2"},
         SampleType::UInt8, "LZW", "2", 64, 32},
        {"lower_case", {"compress=packbits", "tiled=yes"}, SampleType::UInt8, "PACKBITS", "", 256, 256},
        {"none_strips", {"COMPRESS=NONE", "BLOCKYSIZE=5"}, SampleType::Float32, "", "", 100, 5},
        {"float_predictor", {"COMPRESS=DEFLATE", "PREDICTOR=3", "ZLEVEL=9"}, SampleType::Float32, "DEFLATE",
         "3", 100, 90},  // one strip: 64 KiB hold 163 rows of 400 bytes
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.name);
        const OutputRaster raster = ramp(100, 90, c.type);
        const std::string path = dir_ + "/" + c.name + ".tif";
        write_raster(path, raster, {}, with_options(c.options));
        const auto info = test::gdalinfo(path);
        const auto& structure = info["metadata"]["IMAGE_STRUCTURE"];
        EXPECT_EQ(structure["COMPRESSION"].string, c.compression);
        EXPECT_EQ(structure["PREDICTOR"].string, c.predictor);
        EXPECT_EQ(info["bands"][0]["block"][0].number, c.block_x);
        EXPECT_EQ(info["bands"][0]["block"][1].number, c.block_y);
        const auto expected = c.type == SampleType::UInt8 ? as_floats(raster.bands_u8[0]) : raster.bands_f32[0];
        EXPECT_EQ(read_back(path, 0), expected);
    }
}

TEST_F(Writer, BigTiffOnRequest) {
    const std::string path = dir_ + "/big.tif";
    write_raster(path, ramp(40, 30, SampleType::UInt8), {}, with_options({"BIGTIFF=YES", "TILED=YES",
                                                                          "BLOCKXSIZE=16", "BLOCKYSIZE=16"}));
    std::ifstream file(path, std::ios::binary);
    unsigned char header[4] = {};
    file.read(reinterpret_cast<char*>(header), 4);
    EXPECT_EQ(header[0] == 'I' ? header[2] : header[3], 43);  // BigTIFF's version number
    EXPECT_EQ(read_back(path, 0), as_floats(ramp(40, 30, SampleType::UInt8).bands_u8[0]));
}

TEST_F(Writer, FloatNanNodataAndReadDemRoundTrip) {
    OutputRaster raster = ramp(33, 17, SampleType::Float32);
    raster.bands_f32[0][5] = std::nanf("");
    raster.nodata = std::nan("");
    const std::string path = dir_ + "/float.tif";
    write_raster(path, raster, {}, with_options({"TILED=YES", "BLOCKXSIZE=16", "BLOCKYSIZE=16"}));
    const Dem dem = read_dem(path);
    ASSERT_TRUE(dem.nodata.has_value());
    EXPECT_TRUE(std::isnan(*dem.nodata));
    EXPECT_EQ(dem.nodata_count, 1u);
    EXPECT_TRUE(same_heights(dem.heights, raster.bands_f32[0]));
    HILLSHADOW_NEED_TOOLS(test::have_program("gdalinfo"), "gdalinfo");
    EXPECT_EQ(test::gdalinfo(path)["bands"][0]["noDataValue"].string, "NaN");
}

TEST_F(Writer, SeveralBandsWithDescriptions) {
    require_gdalinfo();
    OutputRaster raster = ramp(20, 10, SampleType::UInt8, 3);
    raster.band_descriptions = {"shadow", "sun <visible> & \"lit\" 'x'", ""};
    const std::string path = dir_ + "/bands.tif";
    write_raster(path, raster, {}, {});
    const auto info = test::gdalinfo(path);
    ASSERT_EQ(info["bands"].array.size(), 3u);
    EXPECT_EQ(info["bands"][0]["description"].string, "shadow");
    EXPECT_EQ(info["bands"][1]["description"].string, "sun <visible> & \"lit\" 'x'");
    EXPECT_EQ(info["bands"][2]["description"].string, "");
    for (int b = 0; b < 3; ++b) EXPECT_EQ(read_back(path, b), as_floats(raster.bands_u8[b])) << b;

    const std::string tiled = dir_ + "/bands_tiled.tif";
    write_raster(tiled, raster, {}, with_options({"TILED=YES", "BLOCKXSIZE=16", "BLOCKYSIZE=16"}));
    for (int b = 0; b < 3; ++b) EXPECT_EQ(read_back(tiled, b), as_floats(raster.bands_u8[b])) << b;
    EXPECT_EQ(test::gdalinfo(tiled)["bands"][2]["block"][0].number, 16.0);
}

TEST_F(Writer, ExrAndPng) {
    const OutputRaster floats = ramp(12, 7, SampleType::Float32);
    write_raster(dir_ + "/f.exr", floats, {}, {});
    const Dem exr = read_dem(dir_ + "/f.exr");
    EXPECT_EQ(exr.channel, "Y");
    EXPECT_EQ(exr.heights, floats.bands_f32[0]);

    const OutputRaster bytes = ramp(12, 7, SampleType::UInt8, 2);
    write_raster(dir_ + "/u.exr", bytes, {}, {});
    EXPECT_EQ(read_back(dir_ + "/u.exr", 0), as_floats(bytes.bands_u8[0]));  // 0..255, not 0..1
    write_raster(dir_ + "/u.png", bytes, {}, {});
    EXPECT_EQ(read_back(dir_ + "/u.png", 1), as_floats(bytes.bands_u8[1]));
    // -of wins over the extension.
    write_raster(dir_ + "/really_png.tif", bytes, {}, with_options({}, "png"));
    auto in = OIIO::ImageInput::open(dir_ + "/really_png.tif");
    ASSERT_TRUE(in);
    EXPECT_STREQ(in->format_name(), "png");
}

TEST_F(Writer, FailedWriteLeavesNothingBehind) {
    const std::string path = dir_ + "/out.png";
    EXPECT_NE(usage_error_of([&] { write_raster(path, ramp(8, 8, SampleType::Float32), {}, {}); }), "");
    EXPECT_TRUE(test::files_in(dir_).empty());

    // A failed rewrite keeps the previous file.
    write_raster(path, ramp(8, 8, SampleType::UInt8), {}, {});
    const auto before = fs::file_size(path);
    EXPECT_NE(usage_error_of([&] { write_raster(path, ramp(8, 8, SampleType::Float32), {}, {}); }), "");
    EXPECT_EQ(test::files_in(dir_), std::vector<std::string>{"out.png"});
    EXPECT_EQ(fs::file_size(path), before);

    const std::string tif = dir_ + "/p3.tif";
    EXPECT_EQ(usage_error_of([&] { write_raster(tif, ramp(8, 8, SampleType::UInt8), {}, with_options({"PREDICTOR=3"})); }),
              "-co PREDICTOR=3: floating-point prediction needs Float32 data");
    EXPECT_EQ(test::files_in(dir_), std::vector<std::string>{"out.png"});
}

TEST_F(Writer, MismatchedBandsAreAnError) {
    OutputRaster raster = ramp(8, 8, SampleType::UInt8);
    raster.bands_u8[0].pop_back();
    EXPECT_THROW(write_raster(dir_ + "/bad.tif", raster, {}, {}), Error);
    EXPECT_TRUE(test::files_in(dir_).empty());
}

TEST(CreationOptions, BadOptionsAreUsageErrors) {
    const auto check = [](std::vector<std::string> options) {
        return usage_error_of([&] { validate_creation_options(options, OutputFormat::GTiff); });
    };
    EXPECT_EQ(check({"COMPRESS=ZIP"}), "-co COMPRESS=ZIP: unknown value (expected NONE, LZW, DEFLATE, PACKBITS)");
    EXPECT_EQ(check({"QUALITY=5"}), "-co QUALITY=5: unknown creation option (expected COMPRESS, ZLEVEL, PREDICTOR, "
                                    "TILED, BLOCKXSIZE, BLOCKYSIZE, BIGTIFF)");
    EXPECT_EQ(check({"ZLEVEL=12"}), "-co ZLEVEL=12: expected an integer from 1 to 9");
    EXPECT_EQ(check({"PREDICTOR=4"}), "-co PREDICTOR=4: expected an integer from 1 to 3");
    EXPECT_EQ(check({"TILED=MAYBE"}), "-co TILED=MAYBE: unknown value (expected YES, NO)");
    EXPECT_EQ(check({"BIGTIFF=ALWAYS"}), "-co BIGTIFF=ALWAYS: unknown value (expected YES, NO, IF_NEEDED, IF_SAFER)");
    EXPECT_EQ(check({"TILED=YES", "BLOCKXSIZE=100"}), "-co BLOCKXSIZE=100: tile sizes must be multiples of 16");
    EXPECT_EQ(check({"TILED=YES", "BLOCKYSIZE=8192"}), "-co BLOCKYSIZE=8192: expected an integer from 16 to 4096");
    EXPECT_EQ(check({"BLOCKYSIZE=0"}), "-co BLOCKYSIZE=0: expected an integer from 1 to 1073741824");
    EXPECT_EQ(check({"COMPRESS"}), "-co COMPRESS: expected KEY=VALUE");
    EXPECT_EQ(check({"compress=lzw", "Tiled=Yes", "blockxsize=32", "BIGTIFF=if_safer", "ZLEVEL=1"}), "");
    EXPECT_EQ(usage_error_of([] { validate_creation_options({"COMPRESS=LZW"}, OutputFormat::EXR); }),
              "-co COMPRESS=LZW: creation options apply to GTiff output only");
    EXPECT_NE(usage_error_of([] { validate_creation_options({"TILED=YES"}, OutputFormat::PNG); }), "");
}

TEST(OutputFormat, FromNameOrExtension) {
    EXPECT_EQ(resolve_output_format("", "a/b.tif"), OutputFormat::GTiff);
    EXPECT_EQ(resolve_output_format("", "b.TIFF"), OutputFormat::GTiff);
    EXPECT_EQ(resolve_output_format("", "b.exr"), OutputFormat::EXR);
    EXPECT_EQ(resolve_output_format("", "b.Png"), OutputFormat::PNG);
    EXPECT_EQ(resolve_output_format("gtiff", "b.png"), OutputFormat::GTiff);
    EXPECT_EQ(resolve_output_format("EXR", "b"), OutputFormat::EXR);
    EXPECT_EQ(usage_error_of([] { resolve_output_format("", "x.foo"); }),
              "cannot tell the output format of 'x.foo'; use -of GTiff|EXR|PNG");
    EXPECT_NE(usage_error_of([] { resolve_output_format("JPEG", "x.tif"); }), "");
}

TEST(OutputWritable, ReasonsAreNamed) {
    const std::string dir = test::scratch_dir("writable");
    EXPECT_NO_THROW(check_output_writable(dir + "/x.tif"));
    EXPECT_NO_THROW(check_output_writable("relative_name.tif"));
    const std::string missing = dir + "/out/dir/x.tif";
    try {
        check_output_writable(missing);
        ADD_FAILURE() << "no error";
    } catch (const Error& e) {
        EXPECT_EQ(std::string(e.what()), missing + ": cannot write: directory '" + dir + "/out/dir' does not exist");
    }
    EXPECT_THROW(check_output_writable(dir), Error);  // a directory
    std::ofstream(dir + "/file") << "x";
    EXPECT_THROW(check_output_writable(dir + "/file/x.tif"), Error);
    EXPECT_TRUE(test::files_in(dir) == std::vector<std::string>{"file"});
}

}  // namespace
}  // namespace hillshadow
