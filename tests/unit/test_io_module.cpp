// The OpenImageIO module: EXR and PNG go through it, GeoTIFFs never need it, its exceptions are
// caught as hillshadow::Error in the program, and a module that cannot be loaded is one error
// line naming the file and dlerror()'s reason.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>

#include <gtest/gtest.h>

#include "hillshadow/error.hpp"
#include "hillshadow/io.hpp"
#include "hillshadow/raster.hpp"
#include "unit/test_io_support.hpp"

namespace hillshadow {
namespace {

namespace fs = std::filesystem;

const char* const kModuleVariable = "HILLSHADOW_OIIO_MODULE";

// Sets HILLSHADOW_OIIO_MODULE for one test and restores it afterwards.
class ModuleVariable {
public:
    explicit ModuleVariable(const std::string& value) {
        if (const char* old = std::getenv(kModuleVariable)) old_ = old;
        ::setenv(kModuleVariable, value.c_str(), 1);
    }
    ~ModuleVariable() {
        if (old_) ::setenv(kModuleVariable, old_->c_str(), 1);
        else ::unsetenv(kModuleVariable);
    }
    ModuleVariable(const ModuleVariable&) = delete;
    ModuleVariable& operator=(const ModuleVariable&) = delete;

private:
    std::optional<std::string> old_;
};

OutputRaster float_ramp(int width, int height) {
    OutputRaster r;
    r.width = width;
    r.height = height;
    r.type = SampleType::Float32;
    auto& band = r.bands_f32.emplace_back(std::size_t(width) * height);
    for (std::size_t i = 0; i < band.size(); ++i) band[i] = float(i) * 0.25f - 3.0f;
    return r;
}

OutputRaster byte_ramp(int width, int height) {
    OutputRaster r;
    r.width = width;
    r.height = height;
    auto& band = r.bands_u8.emplace_back(std::size_t(width) * height);
    for (std::size_t i = 0; i < band.size(); ++i) band[i] = std::uint8_t(i % 7);
    return r;
}

template <class F>
std::string error_of(F&& f) {
    try {
        f();
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}

bool module_is_loaded() {
    std::ifstream maps("/proc/self/maps");
    std::string line;
    while (std::getline(maps, line))
        if (line.find("hillshadow_oiio.so") != std::string::npos) return true;
    return false;
}

TEST(OiioModule, ExrRoundTripGoesThroughTheModule) {
    const std::string path = test::scratch_dir_for_this_test() + "/ramp.exr";
    const OutputRaster ramp = float_ramp(7, 5);
    write_raster(path, ramp, {}, {});
    const Dem dem = read_dem(path);
    EXPECT_EQ(dem.format, "openexr");
    EXPECT_EQ(dem.sample_type, "float32");
    EXPECT_EQ(dem.channel, "Y");
    EXPECT_EQ(dem.heights, ramp.bands_f32[0]);
    EXPECT_TRUE(module_is_loaded());
}

TEST(OiioModule, ItsErrorsAreCaughtAsHillshadowErrors) {
    const std::string dir = test::scratch_dir_for_this_test();
    const std::string path = dir + "/cut.exr";
    write_raster(dir + "/whole.exr", float_ramp(64, 64), {}, {});
    fs::copy_file(dir + "/whole.exr", path);
    fs::resize_file(path, fs::file_size(path) / 2);
    // Thrown inside the module, caught here by the program's own type.
    bool caught = false;
    try {
        read_dem(path);
    } catch (const Error& e) {
        caught = true;
        EXPECT_EQ(std::string(e.what()).rfind(path + ": ", 0), 0u) << e.what();
        EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
    } catch (...) {
        ADD_FAILURE() << "an exception from the module was not caught as hillshadow::Error";
    }
    EXPECT_TRUE(caught);
    EXPECT_TRUE(module_is_loaded());
}

TEST(OiioModule, ChannelErrorsFromTheModuleKeepTheirText) {
    const std::string path = test::scratch_dir_for_this_test() + "/two.exr";
    OutputRaster two = float_ramp(3, 2);
    two.bands_f32.push_back(two.bands_f32[0]);
    two.band_descriptions = {"elevation", "slope"};
    write_raster(path, two, {}, {});
    EXPECT_THROW(read_dem(path, "height"), Error);
    EXPECT_EQ(error_of([&] { read_dem(path, "9"); }).rfind(path + ": no channel '9' (available: ", 0), 0u);
    EXPECT_EQ(read_dem(path, "slope").channel, "slope");
}

TEST(OiioModule, MissingModuleIsOneErrorLineForReading) {
    const std::string path = test::scratch_dir_for_this_test() + "/ramp.exr";
    write_raster(path, float_ramp(4, 4), {}, {});
    const std::string missing = "/nonexistent/hillshadow_oiio.so";
    ModuleVariable variable(missing);
    EXPECT_EQ(error_of([&] { read_dem(path); }),
              "cannot read " + path + ": the OpenImageIO module (hillshadow_oiio.so) could not be loaded: " +
                  missing + ": cannot open shared object file: No such file or directory");
}

TEST(OiioModule, MissingModuleIsOneErrorLineForWritingAndLeavesNothing) {
    const std::string dir = test::scratch_dir_for_this_test();
    ModuleVariable variable(dir + "/none.so");
    for (const char* name : {"mask.png", "mask.exr"}) {
        const std::string path = dir + "/" + name;
        const std::string message = error_of([&] { write_raster(path, byte_ramp(4, 3), {}, {}); });
        EXPECT_EQ(message.rfind("cannot write " + path + ": the OpenImageIO module (hillshadow_oiio.so) "
                                "could not be loaded: " + dir + "/none.so: ", 0), 0u) << message;
        EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    }
    EXPECT_TRUE(test::files_in(dir).empty());
}

TEST(OiioModule, NotASharedObjectIsReported) {
    const std::string dir = test::scratch_dir_for_this_test();
    std::ofstream(dir + "/bogus.so") << "not an ELF file\n";
    write_raster(dir + "/ramp.exr", float_ramp(2, 2), {}, {});
    ModuleVariable variable(dir + "/bogus.so");
    const std::string message = error_of([&] { read_dem(dir + "/ramp.exr"); });
    EXPECT_EQ(message.rfind("cannot read " + dir + "/ramp.exr: the OpenImageIO module (hillshadow_oiio.so) "
                            "could not be loaded: " + dir + "/bogus.so: ", 0), 0u) << message;
}

TEST(OiioModule, GeoTiffsNeverNeedIt) {
    const std::string dir = test::scratch_dir_for_this_test();
    ModuleVariable variable(dir + "/none.so");  // any attempt to load it would throw
    write_raster(dir + "/ramp.tif", float_ramp(9, 4), {}, {});
    const Dem dem = read_dem(dir + "/ramp.tif");
    EXPECT_EQ(dem.format, "tiff");
    EXPECT_EQ(dem.heights, float_ramp(9, 4).bands_f32[0]);
    // Rejected by the library before the module would be needed.
    OutputRaster floats = float_ramp(2, 2);
    EXPECT_THROW(write_raster(dir + "/f.png", floats, {}, {}), UsageError);
}

}  // namespace
}  // namespace hillshadow
