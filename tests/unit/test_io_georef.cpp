// GeoKey interpretation and geotransforms: hand-made GeoTIFF tags written with write_raster,
// read back with read_dem, and checked against `gdalinfo -json` where GDAL has an opinion.
#include <cmath>

#include <gtest/gtest.h>

#include "hillshadow/error.hpp"
#include "hillshadow/io.hpp"
#include "hillshadow/raster.hpp"
#include "io/gdal_tiff_text.hpp"
#include "io/geotiff_georef.hpp"
#include "unit/test_io_support.hpp"

namespace hillshadow {
namespace {

// GeoKey ids (GeoTIFF 1.0).
enum : std::uint16_t {
    kModelType = 1024, kRasterType = 1025, kCitation = 1026,
    kGeographicType = 2048, kGeogEllipsoid = 2056, kGeogSemiMajor = 2057, kGeogSemiMinor = 2058,
    kGeogInvFlattening = 2059, kProjectedType = 3072, kProjLinearUnits = 3076, kProjLinearUnitSize = 3077,
};
constexpr std::uint16_t kUserDefined = 32767;

// Builds a GeoKeyDirectory; keys must be added in increasing id order, as GeoTIFF requires.
class GeoKeys {
public:
    GeoKeys& put(std::uint16_t key, std::uint16_t value) { return add({key, 0, 1, value}); }
    GeoKeys& put_double(std::uint16_t key, double value) {
        tags_.double_params.push_back(value);
        return add({key, 34736, 1, std::uint16_t(tags_.double_params.size() - 1)});
    }
    GeoKeys& put_ascii(std::uint16_t key, const std::string& text) {
        const auto offset = std::uint16_t(tags_.ascii_params.size());
        tags_.ascii_params += text + "|";
        return add({key, 34737, std::uint16_t(text.size() + 1), offset});
    }
    GeoTiffTags tags(std::vector<double> scale = {30, 30, 0},
                     std::vector<double> tiepoint = {0, 0, 0, 500000, 4000000, 0}) const {
        GeoTiffTags t = tags_;
        t.key_directory = {1, 1, 0, std::uint16_t(keys_.size() / 4)};
        t.key_directory.insert(t.key_directory.end(), keys_.begin(), keys_.end());
        t.pixel_scale = std::move(scale);
        t.tiepoints = std::move(tiepoint);
        return t;
    }

private:
    GeoKeys& add(std::initializer_list<std::uint16_t> entry) {
        keys_.insert(keys_.end(), entry);
        return *this;
    }
    std::vector<std::uint16_t> keys_;
    GeoTiffTags tags_;
};

class GeorefRoundTrip : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = test::scratch_dir_for_this_test();
    }

    // Writes a 4x3 Float32 raster carrying tags and returns its path.
    std::string write_with(const std::string& name, const GeoTiffTags& tags) {
        Georef georef;
        georef.tags = tags;
        return write_with(name, georef);
    }
    std::string write_with(const std::string& name, const Georef& georef) {
        OutputRaster raster;
        raster.width = 4;
        raster.height = 3;
        raster.type = SampleType::Float32;
        raster.bands_f32 = {std::vector<float>(12, 100.0f)};
        const std::string path = dir_ + "/" + name + ".tif";
        write_raster(path, raster, georef, {});
        return path;
    }
    std::string dir_;
};

TEST_F(GeorefRoundTrip, UserDefinedProjectionKeepsEveryKey) {
    const GeoTiffTags tags = GeoKeys()
                                 .put(kModelType, 1)
                                 .put(kRasterType, 1)
                                 .put_ascii(kCitation, "Custom TM on Intl 1924")
                                 .put(kGeographicType, kUserDefined)
                                 .put(kGeogEllipsoid, 7022)
                                 .put(kProjectedType, kUserDefined)
                                 .put(kProjLinearUnits, 9002)
                                 .tags();
    const Dem dem = read_dem(write_with("user_defined", tags));
    EXPECT_TRUE(dem.georef.projected);
    EXPECT_FALSE(dem.georef.geographic);
    EXPECT_FALSE(dem.georef.epsg.has_value());
    ASSERT_TRUE(dem.georef.ellipsoid.has_value());
    EXPECT_EQ(dem.georef.ellipsoid->a, 6378388.0);
    EXPECT_DOUBLE_EQ(1.0 / dem.georef.ellipsoid->f, 297.0);
    EXPECT_EQ(dem.georef.linear_unit_m, 0.3048);
    EXPECT_EQ(dem.georef.citation, "Custom TM on Intl 1924");
    EXPECT_EQ(dem.georef.tags.key_directory, tags.key_directory);
    EXPECT_EQ(dem.georef.tags.ascii_params, tags.ascii_params);
    EXPECT_EQ(dem.georef.tags.pixel_scale, tags.pixel_scale);
    EXPECT_EQ(dem.georef.tags.tiepoints, tags.tiepoints);
}

TEST_F(GeorefRoundTrip, EllipsoidFromEpsgCodes) {
    struct Case {
        const char* name;
        GeoTiffTags tags;
        std::optional<int> epsg;
        double a, inverse_f;
    };
    const Case cases[] = {
        {"nad83_utm11", GeoKeys().put(kModelType, 1).put(kProjectedType, 26911).tags(), 26911, 6378137.0,
         298.257222101},
        {"wgs84_utm33s", GeoKeys().put(kModelType, 1).put(kProjectedType, 32733).tags(), 32733, 6378137.0,
         298.257223563},
        {"nad27", GeoKeys().put(kModelType, 2).put(kGeographicType, 4267).tags(), 4267, 6378206.4,
         6378206.4 / (6378206.4 - 6356583.8)},
        {"ed50", GeoKeys().put(kModelType, 2).put(kGeographicType, 4230).tags(), 4230, 6378388.0, 297.0},
        {"wgs72", GeoKeys().put(kModelType, 2).put(kGeographicType, 4322).tags(), 4322, 6378135.0, 298.26},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.name);
        const Dem dem = read_dem(write_with(c.name, c.tags));
        EXPECT_EQ(dem.georef.epsg, c.epsg);
        ASSERT_TRUE(dem.georef.ellipsoid.has_value());
        EXPECT_EQ(dem.georef.ellipsoid->a, c.a);
        EXPECT_NEAR(1.0 / dem.georef.ellipsoid->f, c.inverse_f, 1e-9);
    }
}

TEST_F(GeorefRoundTrip, EllipsoidFromAxes) {
    const Dem flattening = read_dem(write_with("axes_f", GeoKeys()
                                                             .put(kModelType, 2)
                                                             .put(kGeographicType, kUserDefined)
                                                             .put_double(kGeogSemiMajor, 6378388.0)
                                                             .put_double(kGeogInvFlattening, 297.0)
                                                             .tags()));
    EXPECT_FALSE(flattening.georef.epsg.has_value());
    ASSERT_TRUE(flattening.georef.ellipsoid.has_value());
    EXPECT_EQ(flattening.georef.ellipsoid->a, 6378388.0);
    EXPECT_DOUBLE_EQ(flattening.georef.ellipsoid->f, 1.0 / 297.0);

    const Dem minor = read_dem(write_with("axes_b", GeoKeys()
                                                        .put(kModelType, 2)
                                                        .put(kGeographicType, kUserDefined)
                                                        .put_double(kGeogSemiMajor, 6378206.4)
                                                        .put_double(kGeogSemiMinor, 6356583.8)
                                                        .tags()));
    ASSERT_TRUE(minor.georef.ellipsoid.has_value());
    EXPECT_DOUBLE_EQ(minor.georef.ellipsoid->f, (6378206.4 - 6356583.8) / 6378206.4);
}

TEST_F(GeorefRoundTrip, LinearUnits) {
    const Dem us_feet = read_dem(write_with("us_ft", GeoKeys().put(kModelType, 1).put(kProjectedType, kUserDefined)
                                                         .put(kProjLinearUnits, 9003).tags()));
    EXPECT_DOUBLE_EQ(us_feet.georef.linear_unit_m, 1200.0 / 3937.0);
    const Dem sized = read_dem(write_with("sized", GeoKeys()
                                                       .put(kModelType, 1)
                                                       .put(kProjectedType, kUserDefined)
                                                       .put(kProjLinearUnits, kUserDefined)
                                                       .put_double(kProjLinearUnitSize, 0.5)
                                                       .tags()));
    EXPECT_EQ(sized.georef.linear_unit_m, 0.5);
}

TEST_F(GeorefRoundTrip, PixelIsPointMatchesGdal) {
    const std::string path = write_with("point", GeoKeys().put(kModelType, 2).put(kRasterType, 2)
                                                     .put(kGeographicType, 4326)
                                                     .tags({0.5, 0.25, 0}, {0, 0, 0, 10.0, 50.0, 0}));
    const Dem dem = read_dem(path);
    EXPECT_TRUE(dem.georef.pixel_is_point);
    ASSERT_TRUE(dem.georef.geotransform.has_value());
    EXPECT_EQ(*dem.georef.geotransform, (std::array<double, 6>{9.75, 0.5, 0, 50.125, 0, -0.25}));
    HILLSHADOW_NEED_TOOLS(test::have_program("gdalinfo"), "gdalinfo");
    const auto info = test::gdalinfo(path);
    for (int i = 0; i < 6; ++i) EXPECT_DOUBLE_EQ((*dem.georef.geotransform)[i], info["geoTransform"][i].number);
    EXPECT_EQ(info["metadata"][""]["AREA_OR_POINT"].string, "Point");
}

TEST_F(GeorefRoundTrip, ModelTransformationMatchesGdal) {
    GeoTiffTags tags = GeoKeys().put(kModelType, 1).put(kProjectedType, 32631).tags({}, {});
    tags.transformation = {20, 0, 0, 600000, 0, -20, 0, 5000000, 0, 0, 0, 0, 0, 0, 0, 1};
    const std::string path = write_with("matrix", tags);
    const Dem dem = read_dem(path);
    ASSERT_TRUE(dem.georef.geotransform.has_value());
    EXPECT_EQ(*dem.georef.geotransform, (std::array<double, 6>{600000, 20, 0, 5000000, 0, -20}));
    HILLSHADOW_NEED_TOOLS(test::have_program("gdalinfo"), "gdalinfo");
    const auto info = test::gdalinfo(path);
    for (int i = 0; i < 6; ++i) EXPECT_EQ((*dem.georef.geotransform)[i], info["geoTransform"][i].number);
}

TEST_F(GeorefRoundTrip, RotatedTransformAndZeroPixelSizeAreRejected) {
    GeoTiffTags rotated = GeoKeys().put(kModelType, 1).put(kProjectedType, 32631).tags({}, {});
    rotated.transformation = {20, 1, 0, 600000, 1, -20, 0, 5000000, 0, 0, 0, 0, 0, 0, 0, 1};
    const std::string rotated_path = write_with("rotated", rotated);
    EXPECT_THROW(
        {
            try {
                read_dem(rotated_path);
            } catch (const Error& e) {
                EXPECT_EQ(std::string(e.what()), rotated_path + ": rotated or sheared geotransform is not supported");
                throw;
            }
        },
        Error);
    const std::string flat_path = write_with("flat", GeoKeys().put(kModelType, 1).tags({0, 30, 0}));
    EXPECT_THROW(read_dem(flat_path), Error);
}

TEST_F(GeorefRoundTrip, GeotransformWithoutTagsIsWritten) {
    Georef georef;
    georef.geotransform = std::array<double, 6>{1000, 5, 0, 2000, 0, -5};
    const std::string path = write_with("bare", georef);
    EXPECT_EQ(read_dem(path).georef.geotransform, georef.geotransform);
    HILLSHADOW_NEED_TOOLS(test::have_program("gdalinfo"), "gdalinfo");
    const auto info = test::gdalinfo(path);
    for (int i = 0; i < 6; ++i) EXPECT_EQ((*georef.geotransform)[i], info["geoTransform"][i].number);
}

TEST(Geotransform, FromTiepointAwayFromTheOrigin) {
    GeoTiffTags tags;
    tags.pixel_scale = {2, 3, 0};
    tags.tiepoints = {10, 20, 0, 1000, 5000, 0};  // pixel (10, 20) is at (1000, 5000)
    const auto gt = io::geotransform_of(tags, false, "x.tif");
    ASSERT_TRUE(gt.has_value());
    EXPECT_EQ(*gt, (std::array<double, 6>{980, 2, 0, 5060, 0, -3}));
    EXPECT_FALSE(io::geotransform_of(GeoTiffTags{}, false, "x.tif").has_value());
}

TEST(GdalTiffText, NodataAsGdalWritesIt) {
    EXPECT_EQ(io::gdal_nodata_text(255), "255");
    EXPECT_EQ(io::gdal_nodata_text(-32768), "-32768");
    EXPECT_EQ(io::gdal_nodata_text(std::nan("")), "nan");
    EXPECT_EQ(io::gdal_nodata_text(0.1), "0.1");
    EXPECT_EQ(io::gdal_nodata_text(-3.4028234663852886e38), "-3.4028234663852886e+38");
}

TEST(GdalTiffText, BandDescriptionsAreEscapedTwiceLikeGdal) {
    EXPECT_EQ(io::xml_escape("<a & \"b\">"), "&lt;a &amp; &quot;b&quot;&gt;");
    EXPECT_EQ(io::gdal_metadata_xml({}), "");
    EXPECT_EQ(io::gdal_metadata_xml({"", ""}), "");
    EXPECT_EQ(io::gdal_metadata_xml({"a<b", "", "\"q\" & 'r'"}),
              "<GDALMetadata>\n"
              "  <Item name=\"DESCRIPTION\" sample=\"0\" role=\"description\">a&amp;lt;b</Item>\n"
              "  <Item name=\"DESCRIPTION\" sample=\"2\" role=\"description\">&amp;quot;q&amp;quot; &amp;amp; 'r'</Item>\n"
              "</GDALMetadata>");
}

}  // namespace
}  // namespace hillshadow
