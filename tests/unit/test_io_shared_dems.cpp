// read_dem and write_raster against the real-world DEMs, with `gdalinfo -json` as the oracle.
#include <cmath>
#include <filesystem>
#include <map>

#include <gtest/gtest.h>
#include <OpenImageIO/imageio.h>

#include "hillshadow/error.hpp"
#include "hillshadow/io.hpp"
#include "hillshadow/raster.hpp"
#include "unit/test_io_support.hpp"

namespace hillshadow {
namespace {

namespace fs = std::filesystem;
using test::Json;

// Invalid cells (nodata value or NaN) documented for each shared DEM.
const std::map<std::string, std::size_t> kKnownNodataCounts = {
    {"srtm3_N42E001_pyrenees_voids.tif", 7652},
    {"srtm3_N44E005_ventoux_voids.tif", 4822},
    {"srtm1_N48W125_olympic_halfvoid.tif", 6483876},
    {"ventoux_srtm3_utm31n_90m.tif", 74128},
    {"philondenx_dtm_1m_utm30n_nan.tif", 48799},  // 48 798 zeros (the nodata value) + 1 NaN
    {"luxembourg_elev_30as_nodata.tif", 3942},
    {"srtm3_eastern_turkey_1000.tif", 0},
    {"copernicus_grenoble_500.tif", 0},
    {"bigtujunga_srtm30_utm11n.tif", 0},
    {"jacksboro_fault_3as.tif", 0},
    {"olinda_dem_utm25s.tif", 0},
    {"volcano_maungawhau_10m_nocrs.tif", 0},
};

bool near_relative(double a, double b, double tolerance = 1e-9) {
    return a == b || std::fabs(a - b) <= tolerance * std::max(std::fabs(a), std::fabs(b));
}

void expect_geotransform(const std::optional<std::array<double, 6>>& ours, const Json& gdal,
                         const std::string& what) {
    if (gdal.is_null()) {
        EXPECT_FALSE(ours.has_value()) << what;
        return;
    }
    ASSERT_TRUE(ours.has_value()) << what;
    ASSERT_EQ(gdal.array.size(), 6u) << what;
    for (int i = 0; i < 6; ++i)
        EXPECT_TRUE(near_relative((*ours)[i], gdal[i].number))
            << what << " geotransform[" << i << "]: " << (*ours)[i] << " vs gdalinfo " << gdal[i].number;
}

void expect_nodata(const std::optional<double>& ours, const Json& gdal, const std::string& what) {
    if (gdal.is_null()) {
        EXPECT_FALSE(ours.has_value()) << what;
    } else if (gdal.kind == Json::Kind::String) {  // gdalinfo writes "NaN" as a string
        ASSERT_TRUE(ours.has_value()) << what;
        EXPECT_TRUE(std::isnan(*ours)) << what;
        EXPECT_EQ(gdal.string, "NaN") << what;
    } else {
        ASSERT_TRUE(ours.has_value()) << what;
        EXPECT_EQ(*ours, gdal.number) << what;
    }
}

std::string lower(std::string text) {
    for (char& c : text) c = char(std::tolower(static_cast<unsigned char>(c)));
    return text;
}

// The EPSG code of a whole CRS: the ID that closes its WKT, e.g. `ID["EPSG",4326]]`.
std::optional<int> top_level_epsg(const std::string& wkt) {
    const std::string tail = "]]";
    if (wkt.size() < 12 || wkt.compare(wkt.size() - 2, 2, tail) != 0) return std::nullopt;
    const auto id = wkt.rfind("ID[\"EPSG\",");
    if (id == std::string::npos) return std::nullopt;
    const std::string number = wkt.substr(id + 10, wkt.size() - 2 - (id + 10));
    if (number.empty() || number.find_first_not_of("0123456789") != std::string::npos) return std::nullopt;
    return std::stoi(number);
}

// ELLIPSOID["name",a,inverse_flattening in the WKT.
std::optional<std::pair<double, double>> wkt_ellipsoid(const std::string& wkt) {
    const auto at = wkt.find("ELLIPSOID[\"");
    if (at == std::string::npos) return std::nullopt;
    const auto comma = wkt.find("\",", at + 11);
    if (comma == std::string::npos) return std::nullopt;
    char* end = nullptr;
    const double a = std::strtod(wkt.c_str() + comma + 2, &end);
    const double inverse_f = std::strtod(end + 1, nullptr);
    return std::make_pair(a, inverse_f);
}

void expect_crs(const Georef& georef, const std::string& wkt, const std::string& what) {
    if (wkt.empty()) {
        EXPECT_FALSE(georef.has_crs()) << what;
        return;
    }
    // The first CRS keyword says what it is (a BOUNDCRS wraps its source CRS).
    const auto projcrs = wkt.find("PROJCRS["), geogcrs = wkt.find("GEOGCRS[");
    EXPECT_EQ(georef.projected, projcrs < geogcrs) << what;
    EXPECT_EQ(georef.geographic, geogcrs < projcrs) << what;
    EXPECT_EQ(georef.epsg, top_level_epsg(wkt)) << what;
    if (const auto ellipsoid = wkt_ellipsoid(wkt)) {
        ASSERT_TRUE(georef.ellipsoid.has_value()) << what;
        EXPECT_NEAR(georef.ellipsoid->a, ellipsoid->first, 1e-6) << what;
        EXPECT_NEAR(1.0 / georef.ellipsoid->f, ellipsoid->second, 1e-6) << what;
    }
}

OutputRaster nodata_mask(const Dem& dem) {
    OutputRaster mask;
    mask.width = dem.width;
    mask.height = dem.height;
    mask.type = SampleType::UInt8;
    mask.nodata = 255;
    auto& band = mask.bands_u8.emplace_back(dem.pixel_count());
    for (std::size_t i = 0; i < band.size(); ++i) band[i] = std::isnan(dem.heights[i]) ? 255 : 0;
    return mask;
}

std::size_t count_255(const std::string& path) {
    auto in = OIIO::ImageInput::open(path);
    if (!in) return std::size_t(-1);
    std::vector<unsigned char> pixels(std::size_t(in->spec().width) * in->spec().height);
    if (!in->read_image(0, 0, 0, 1, OIIO::TypeDesc::UINT8, pixels.data())) return std::size_t(-1);
    return std::size_t(std::count(pixels.begin(), pixels.end(), 255));
}

class SharedDemIo : public ::testing::Test {
protected:
    void SetUp() override {
        if (test::shared_dem_dir().empty()) GTEST_SKIP() << "shared DEM folder absent";
        HILLSHADOW_NEED_TOOLS(test::have_program("gdalinfo"), "gdalinfo");
    }
};

TEST_F(SharedDemIo, ReadDemAgreesWithGdalinfo) {
    for (const auto& path : test::shared_tifs()) {
        const std::string name = fs::path(path).filename().string();
        SCOPED_TRACE(name);
        const Dem dem = read_dem(path);
        const Json info = test::gdalinfo(path);
        EXPECT_EQ(dem.width, int(info["size"][0].number));
        EXPECT_EQ(dem.height, int(info["size"][1].number));
        EXPECT_EQ(dem.format, "tiff");
        EXPECT_EQ(dem.channel, "1");
        EXPECT_EQ(dem.sample_type, lower(info["bands"][0]["type"].string));
        expect_geotransform(dem.georef.geotransform, info["geoTransform"], name);
        expect_nodata(dem.nodata, info["bands"][0]["noDataValue"], name);
        expect_crs(dem.georef, info["coordinateSystem"]["wkt"].string, name);
        EXPECT_EQ(dem.georef.pixel_is_point, info["metadata"][""]["AREA_OR_POINT"].string == "Point");
        const std::size_t nan_count = std::size_t(std::count_if(
            dem.heights.begin(), dem.heights.end(), [](float h) { return std::isnan(h); }));
        EXPECT_EQ(dem.nodata_count, nan_count);
        if (auto known = kKnownNodataCounts.find(name); known != kKnownNodataCounts.end()) {
            EXPECT_EQ(dem.nodata_count, known->second);
        }
    }
}

TEST_F(SharedDemIo, WrittenMaskKeepsGeoreferencing) {
    const std::string dir = test::scratch_dir("shared_masks");
    WriteOptions options;
    options.software = "hillshadow-test 0.0";
    options.command_line = "hillshadow mask test";
    for (const auto& path : test::shared_tifs()) {
        const std::string name = fs::path(path).filename().string();
        SCOPED_TRACE(name);
        const Dem dem = read_dem(path);
        const std::string out = dir + "/" + fs::path(path).stem().string() + "_mask.tif";
        write_raster(out, nodata_mask(dem), dem.georef, options);

        const Json in_info = test::gdalinfo(path);
        const Json out_info = test::gdalinfo(out);
        EXPECT_EQ(out_info["coordinateSystem"]["wkt"].string, in_info["coordinateSystem"]["wkt"].string);
        expect_geotransform(dem.georef.geotransform, out_info["geoTransform"], name + " (output)");
        EXPECT_EQ(out_info["metadata"][""]["AREA_OR_POINT"].string, in_info["metadata"][""]["AREA_OR_POINT"].string);
        EXPECT_EQ(out_info["metadata"][""]["TIFFTAG_SOFTWARE"].string, options.software);
        EXPECT_EQ(out_info["metadata"][""]["TIFFTAG_IMAGEDESCRIPTION"].string, options.command_line);
        EXPECT_EQ(out_info["metadata"]["IMAGE_STRUCTURE"]["COMPRESSION"].string, "DEFLATE");
        EXPECT_EQ(out_info["bands"][0]["type"].string, "Byte");
        EXPECT_EQ(out_info["bands"][0]["noDataValue"].number, 255.0);
        EXPECT_EQ(count_255(out), dem.nodata_count);
    }
    EXPECT_EQ(test::files_in(dir).size(), test::shared_tifs().size()) << "temporary files left behind";
}

TEST_F(SharedDemIo, ExrMatchesItsGeoTiff) {
    const std::string dir = test::shared_dem_dir();
    const Dem tif = read_dem(dir + "/srtm3_N42E001_pyrenees_voids.tif");
    const Dem exr = read_dem(dir + "/srtm3_N42E001_pyrenees_voids_f32.exr");
    EXPECT_EQ(exr.format, "openexr");
    EXPECT_EQ(exr.channel, "Y");
    EXPECT_EQ(exr.sample_type, "float32");
    EXPECT_FALSE(exr.nodata.has_value());
    EXPECT_FALSE(exr.georef.geotransform.has_value());
    EXPECT_FALSE(exr.georef.has_crs());
    EXPECT_EQ(exr.nodata_count, 7652u);
    ASSERT_EQ(exr.heights.size(), tif.heights.size());
    std::size_t mismatches = 0;
    for (std::size_t i = 0; i < tif.heights.size(); ++i) {
        const float a = tif.heights[i], b = exr.heights[i];
        if (!(a == b || (std::isnan(a) && std::isnan(b)))) ++mismatches;
    }
    EXPECT_EQ(mismatches, 0u);
    // Naming the only channel works too.
    EXPECT_EQ(read_dem(dir + "/srtm3_N42E001_pyrenees_voids_f32.exr", "Y").channel, "Y");
    EXPECT_EQ(read_dem(dir + "/srtm3_N42E001_pyrenees_voids_f32.exr", "1").channel, "Y");
}

TEST_F(SharedDemIo, PixelIsPointShiftsTheOriginByHalfAPixel) {
    const Dem dem = read_dem(test::shared_dem_dir() + "/copernicus_grenoble_500.tif");
    ASSERT_TRUE(dem.georef.pixel_is_point);
    ASSERT_TRUE(dem.georef.geotransform.has_value());
    ASSERT_GE(dem.georef.tags.tiepoints.size(), 6u);
    const auto& gt = *dem.georef.geotransform;
    const auto& tie = dem.georef.tags.tiepoints;
    EXPECT_DOUBLE_EQ(gt[0], tie[3] - tie[0] * gt[1] - gt[1] / 2);
    EXPECT_DOUBLE_EQ(gt[3], tie[4] - tie[1] * gt[5] - gt[5] / 2);
    EXPECT_EQ(dem.georef.epsg, 4326);
}

TEST_F(SharedDemIo, UserDefinedProjectionHasNoEpsgButKeepsItsEllipsoid) {
    const Dem dem = read_dem(test::shared_dem_dir() + "/olinda_dem_utm25s.tif");
    EXPECT_TRUE(dem.georef.projected);
    EXPECT_FALSE(dem.georef.epsg.has_value());
    ASSERT_TRUE(dem.georef.ellipsoid.has_value());
    EXPECT_NEAR(1.0 / dem.georef.ellipsoid->f, 298.257222101, 1e-9);  // GRS 1980
    EXPECT_EQ(dem.georef.citation, "UTM Zone 25, Southern Hemisphere");
    EXPECT_EQ(dem.georef.linear_unit_m, 1.0);
}

TEST_F(SharedDemIo, NoCrsFileHasAGeotransformOnly) {
    const Dem dem = read_dem(test::shared_dem_dir() + "/volcano_maungawhau_10m_nocrs.tif");
    EXPECT_FALSE(dem.georef.has_crs());
    ASSERT_TRUE(dem.georef.geotransform.has_value());
    EXPECT_EQ((*dem.georef.geotransform)[1], 10.0);
    EXPECT_EQ((*dem.georef.geotransform)[3], 610.0);
}

}  // namespace
}  // namespace hillshadow
