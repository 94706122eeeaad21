// hillshadow — DEM rasters and their georeferencing.
//
// Conventions:
//  * Grids are row-major, row 0 is the top row of the file (north for north-up rasters),
//    column 0 the left column. Index = row * width + col.
//  * Heights are float32 in the file's vertical units. Every Int16/UInt16 and Float32 value is
//    exact in float32; Int32/UInt32/Float64 are rounded to the nearest float32.
//  * Nodata: any cell equal to the declared nodata value (GDAL_NODATA tag), and any NaN, is
//    stored as a quiet NaN in Dem::heights. The declared value is kept in Dem::nodata.
//  * Geotransform: GDAL's convention, six numbers (x0, dx, rx, y0, ry, dy) mapping the pixel
//    *corner* (col, row) to (x0 + col*dx + row*rx, y0 + col*ry + row*dy). For PixelIsPoint
//    files the origin is shifted by half a pixel exactly as GDAL does, so the numbers equal
//    what `gdalinfo` prints. Rotated or sheared transforms (rx or ry != 0) are rejected.
//  * Errors: hillshadow::Error (see error.hpp), one line naming the file.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace hillshadow {

/// GeoTIFF georeferencing tags exactly as found in the file, so that a written raster can carry
/// every GeoKey (EPSG codes and user-defined ones alike) without reinterpretation.
struct GeoTiffTags {
    std::vector<std::uint16_t> key_directory;  ///< GeoKeyDirectoryTag (34735)
    std::vector<double> double_params;         ///< GeoDoubleParamsTag (34736)
    std::string ascii_params;                  ///< GeoAsciiParamsTag (34737)
    std::vector<double> pixel_scale;           ///< ModelPixelScaleTag (33550)
    std::vector<double> tiepoints;             ///< ModelTiepointTag (33922)
    std::vector<double> transformation;        ///< ModelTransformationTag (34264)
    bool empty() const {
        return key_directory.empty() && pixel_scale.empty() && tiepoints.empty() &&
               transformation.empty();
    }
    /// The same GeoKeys, verbatim (the tiles of one folder): the same CRS, whatever it is.
    bool same_geokeys(const GeoTiffTags& o) const {
        return !key_directory.empty() && key_directory == o.key_directory && double_params == o.double_params &&
               ascii_params == o.ascii_params;
    }
};

/// A reference ellipsoid: equatorial radius a (metres) and flattening f (0 for a sphere).
struct Ellipsoid {
    double a = 6378137.0;
    double f = 1.0 / 298.257223563;
};

struct Georef {
    std::optional<std::array<double, 6>> geotransform;  ///< GDAL order, see the header comment
    bool pixel_is_point = false;      ///< GTRasterTypeGeoKey == RasterPixelIsPoint
    bool geographic = false;          ///< GTModelTypeGeoKey == ModelTypeGeographic (lat/lon degrees)
    bool projected = false;           ///< GTModelTypeGeoKey == ModelTypeProjected
    std::optional<int> epsg;          ///< ProjectedCSTypeGeoKey or GeographicTypeGeoKey, if an EPSG code
    std::optional<Ellipsoid> ellipsoid;  ///< of the geographic CRS (or of the projected CRS's base), when known (libgeotiff, PROJ's database)
    double linear_unit_m = 1.0;       ///< metres per projected linear unit (ProjLinearUnitsGeoKey, else the EPSG CRS's)
    std::string citation;             ///< GTCitationGeoKey / PCSCitationGeoKey / GeogCitationGeoKey, if any
    GeoTiffTags tags;                 ///< verbatim, for writing

    bool has_crs() const { return geographic || projected || epsg.has_value(); }
};

/// A rectangle of a raster's pixels: columns x0 .. x0 + width - 1, rows y0 .. y0 + height - 1
/// (gdal_translate -srcwin's numbers). Offsets may be negative where a window reaches
/// beyond the raster it is measured in (context around a tile).
struct PixelWindow {
    int x0 = 0, y0 = 0, width = 0, height = 0;

    bool empty() const { return width <= 0 || height <= 0; }
    std::size_t pixel_count() const { return empty() ? 0 : std::size_t(width) * std::size_t(height); }
    bool contains(const PixelWindow& o) const {
        return o.x0 >= x0 && o.y0 >= y0 && o.x0 + o.width <= x0 + width && o.y0 + o.height <= y0 + height;
    }
    friend bool operator==(const PixelWindow& a, const PixelWindow& b) {
        return a.x0 == b.x0 && a.y0 == b.y0 && a.width == b.width && a.height == b.height;
    }
};

/// A single-band DEM in memory.
struct Dem {
    int width = 0;
    int height = 0;
    std::vector<float> heights;       ///< width*height, nodata as NaN
    std::optional<double> nodata;     ///< declared nodata value (GDAL_NODATA), if any
    std::size_t nodata_count = 0;     ///< cells that are nodata (declared value or NaN)
    std::string sample_type;          ///< "int16", "uint16", "int32", "uint32", "float32", "float64", "half"
    std::string channel;              ///< the channel read: its name (EXR) or 1-based band number
    std::string format;               ///< "tiff" or "openexr" (OpenImageIO's format name)
    Georef georef;

    std::size_t pixel_count() const { return std::size_t(width) * std::size_t(height); }
};

/// Reads one band of a DEM: TIFF pixels with libtiff and georeferencing with libgeotiff; any
/// other raster (OpenEXR float or half, ...) through OpenImageIO, loaded on first use.
/// @param path  GeoTIFF (Int16, UInt16, Int32, UInt32, Float32, Float64, half, packed NBITS;
///              strips or tiles; any compression libtiff reads; BigTIFF) or OpenEXR.
/// @param band  "" = the only band/channel (an error when there are several); otherwise a
///              1-based band number, or an EXR channel name.
/// @exception Error  missing or unreadable file, not a raster, truncated data, ambiguous or
///                   unknown band, rotated/sheared geotransform, zero pixel size.
Dem read_dem(const std::string& path, const std::string& band = "");

}  // namespace hillshadow
