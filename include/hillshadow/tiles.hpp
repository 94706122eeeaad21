// hillshadow — seamless tiles: the terrain around a target (a tile, or a window of a large
// DEM) that can cast shadows into it, read from the input and from context rasters.
//
// Conventions:
//  * Pixel windows (raster.hpp PixelWindow) are in the *input's* pixel grid: column 0, row 0
//    is the input's top-left pixel; context beyond the input has negative or large offsets.
//  * Context rasters must share the input's CRS (same EPSG code, or the same GeoKeys for a
//    user-defined CRS) and pixel grid (the same pixel size, origins an integral number of
//    pixels apart, within 1e-6 pixel). Areas no raster covers, and nodata, are no terrain.
//    Where rasters overlap, the later one in the list wins; the input always supplies its own
//    pixels. Tiles given directly are checked when the mosaic is opened; the sources of a VRT
//    only when a read meets them (a continent-wide VRT costs a job only the tiles it reads).
//  * Exactness: a target computed with context equals the same pixels of the run on the whole
//    mosaic (the ray arithmetic is translation-invariant, shadow.hpp). Only the terrain that
//    can shadow the target is read: toward the light, up to
//        reach = (highest terrain - lowest target height) / tan(altitude)
//    with the highest terrain bounded by kHighestTerrainM (no terrain on the Earth is higher;
//    converted to feet for heights in feet) for rasters on an Earth CRS; for anything else,
//    or when a cell read is
//    higher, by the whole context's own maximum (then read in full).
//  * Errors: hillshadow::Error (one line naming the file) for unreadable or mismatched
//    context; UsageError for windows outside the input.
#pragma once

#include <algorithm>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "hillshadow/light.hpp"
#include "hillshadow/raster.hpp"

namespace hillshadow {

namespace io {
struct TiffProbe;
}

/// An upper bound of every terrain height on the Earth, metres: Everest is 8849 m above the
/// geoid, the geoid is at most 85 m above the ellipsoid, and the rest is margin. Never wrong
/// for orthometric or ellipsoidal heights of real terrain, buildings and snow included.
inline constexpr double kHighestTerrainM = 9000.0;

/// Ray steps (canonical v-lines, light.hpp) that can hold terrain shadowing a point at or
/// above lowest_target: every step k >= the result has lowest_target + s * k >= highest in
/// the arithmetic of the reference ray cast (core/ray.hpp), so no sample there can occlude.
/// 0 when nothing can (highest <= lowest_target, or the sun below the horizon: then every
/// pixel is in shadow anyway). Saturates at max_steps.
int shadow_reach_steps(const CanonicalLight& light, double lowest_target, double highest, int max_steps);

/// Ray steps that span `distance` horizontal units of ground toward the light (at least 1).
int steps_for_distance(const LightParams& params, const CanonicalLight& light, double distance);

/// The window, in the same pixel grid as target, holding every cell that the samples of
/// rays from target's pixels read within `steps` steps toward the light (target included).
PixelWindow shadow_context_window(const PixelWindow& target, const CanonicalLight& light, int steps);

/// The smallest window holding both (an empty window is ignored).
PixelWindow window_union(const PixelWindow& a, const PixelWindow& b);
/// Their common part (empty when they do not meet).
PixelWindow window_intersection(const PixelWindow& a, const PixelWindow& b);
/// The window grown by `margin` pixels on every side.
PixelWindow window_grown(const PixelWindow& w, int margin);

/// The cells of `window` (inside the grid) of a row-major grid `width` cells wide.
template <typename T>
std::vector<T> crop_grid(const std::vector<T>& grid, int width, const PixelWindow& window) {
    std::vector<T> out(window.pixel_count());
    for (int r = 0; r < window.height; ++r) {
        const T* from = grid.data() + std::size_t(window.y0 + r) * std::size_t(width) + std::size_t(window.x0);
        std::copy(from, from + window.width, out.data() + std::size_t(r) * std::size_t(window.width));
    }
    return out;
}

/// The inverse: `part` (window.width x window.height) written into a grid `width` cells wide.
template <typename T>
void paste_grid(const std::vector<T>& part, const PixelWindow& window, std::vector<T>& grid, int width) {
    for (int r = 0; r < window.height; ++r)
        std::copy_n(part.data() + std::size_t(r) * std::size_t(window.width), window.width,
                    grid.data() + std::size_t(window.y0 + r) * std::size_t(width) + std::size_t(window.x0));
}

/// A VRT's path and text, shared by its sources until they are parsed.
struct VrtDocument {
    std::string path;
    std::string_view text;              ///< the file's bytes
    std::shared_ptr<const void> bytes;  ///< what holds them (a read-only mapping of the file)
};

/// One raster of a mosaic: which band of which file, and where its pixels lie.
struct MosaicSource {
    std::string path;
    std::string band;         ///< as read_dem's band argument
    PixelWindow file_window;  ///< the pixels taken from the file, in the file's own grid
    int x0 = 0, y0 = 0;       ///< where file_window's top-left pixel lies in the input's grid
    std::optional<double> extra_nodata;  ///< a VRT source's <NODATA>, besides the file's own
    /// A VRT source not parsed yet: the text of its element (vrt->text[vrt_begin, vrt_end)),
    /// parsed when a read meets its placement, so that a VRT of 20 000 tiles costs a scan and
    /// the few tiles a target reaches. Until then `path` and `band` are empty and
    /// `file_window` holds the element's DstRect (VRT grid), as the scan read it.
    std::shared_ptr<const VrtDocument> vrt;
    std::size_t vrt_begin = 0, vrt_end = 0;
};

/// The input DEM and its context: what a target can be cut from and shadowed by.
class DemMosaic {
public:
    /// Opens the input and every context raster's header (GeoTIFF tiles, or VRT mosaics as
    /// gdalbuildvrt writes them over GeoTIFFs) and checks CRS and grid. No pixels are read.
    /// @exception Error  see the header comment.
    DemMosaic(const std::string& input, const std::string& band, const std::vector<std::string>& context);

    /// The input's size, georeferencing, nodata and sample type; heights empty.
    const Dem& input() const { return input_; }
    /// The bounding box of every source, in the input's pixel grid (the input included).
    const PixelWindow& extent() const { return extent_; }
    const std::vector<MosaicSource>& sources() const { return sources_; }
    /// How many sources (the input included) have pixels in `window`: the rasters a read of
    /// it opens, at most (a VRT's entry for the input itself is not read).
    std::size_t sources_meeting(const PixelWindow& window) const;
    /// Whether kHighestTerrainM bounds every height (metres on an Earth CRS).
    bool earth_bound_applies() const { return earth_bound_; }

    /// The heights of `window` (any window; NaN where no source covers it), as a Dem whose
    /// georeferencing is the input's moved to the window's origin.
    Dem read(const PixelWindow& window) const;

    /// The highest valid height of every source, reading them all (the fallback bound).
    double highest_height() const;

    /// What a run holds in memory per pixel of the windows it reads, for read()'s check
    /// against the memory available: by default a mask's (about 20 bytes); a series holds
    /// its products and masks as well.
    void set_peak_bytes_per_pixel(double bytes) { peak_bytes_per_pixel_ = bytes; }
    double peak_bytes_per_pixel() const { return peak_bytes_per_pixel_; }

private:
    /// probe: the tile's tags read directly (io/tiff_probe.hpp), null where they could not be.
    void add_tiff(const std::string& path, const std::string& band, const io::TiffProbe* probe);
    void add_vrt(const std::string& path, const std::string& band);
    /// A context source's CRS, grid and extent, when it is read.
    void check_source(const Dem& header, const MosaicSource& source) const;

    std::string input_path_;
    Dem input_;
    std::vector<float> input_pixels_;    ///< a non-TIFF input, read whole (no windowed reader)
    std::vector<MosaicSource> sources_;  ///< context first, the input last
    PixelWindow extent_;
    bool earth_bound_ = false;
    double peak_bytes_per_pixel_;  ///< set by the constructor
};

/// The input's georeferencing moved to a window's origin (geotransform and model tags), as
/// gdal_translate -srcwin writes it.
Georef georef_of_window(const Georef& georef, const PixelWindow& window);

/// gdal_translate -projwin's window: ULX ULY LRX LRY in CRS units to the pixels whose area it
/// covers (rounded to the nearest pixel edge, as GDAL does). @exception UsageError no geotransform.
PixelWindow window_from_projwin(const Georef& georef, double ulx, double uly, double lrx, double lry);

}  // namespace hillshadow
