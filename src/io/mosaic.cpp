// DemMosaic: the input DEM and the rasters around it on one pixel grid, read by windows
// (only the strips or tiles that meet a window are decoded). See include/hillshadow/tiles.hpp.
#include <algorithm>
#include <optional>
#include <cmath>
#include <filesystem>
#include <iterator>
#include <limits>

#include "hillshadow/error.hpp"
#include "hillshadow/geodesy.hpp"
#include "hillshadow/tiles.hpp"
#include "io/input_file.hpp"
#include "io/raster_budget.hpp"
#include "io/tiff_probe.hpp"
#include "io/tiff_reader.hpp"
#include "io/tiff_sanity.hpp"
#include "io/vrt.hpp"

namespace hillshadow {
namespace {

/// NaN cells, counted on every thread (a serial pass over a 2048^2 DEM took 3 ms).
std::size_t count_nan(const std::vector<float>& heights) {
    const float* h = heights.data();
    const std::ptrdiff_t n = std::ptrdiff_t(heights.size());
    std::size_t count = 0;
#pragma omp parallel for simd schedule(static) reduction(+ : count)
    for (std::ptrdiff_t i = 0; i < n; ++i) count += h[i] != h[i];  // true for NaN only
    return count;
}

namespace fs = std::filesystem;
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr double kLatticeTolerance = 1e-6;  ///< pixels: how far off the input's lattice an origin may be
constexpr std::uint16_t kAsciiParamsTag = 34737;

/// GeoKey entries (key, location, count, value) whose values are not citations: two CRSs are
/// the same when these and the double parameters agree (the text of citations may differ).
std::vector<std::uint16_t> crs_keys(const GeoTiffTags& t) {
    std::vector<std::uint16_t> keys;
    for (std::size_t i = 4; i + 3 < t.key_directory.size(); i += 4)
        if (t.key_directory[i + 1] != kAsciiParamsTag) keys.insert(keys.end(), &t.key_directory[i], &t.key_directory[i + 4]);
    return keys;
}

bool same_crs(const Georef& a, const Georef& b) {
    if (a.tags.same_geokeys(b.tags)) return true;  // no PROJ for the tiles of one folder
    // Located CRSs compare as PROJ objects (an EPSG code and its spelled-out GeoKeys agree).
    if (const auto equivalent = equivalent_crs(a, b)) return *equivalent;
    if (a.geographic != b.geographic || a.projected != b.projected) return false;
    if (a.epsg || b.epsg) return a.epsg == b.epsg;
    return crs_keys(a.tags) == crs_keys(b.tags) && a.tags.double_params == b.tags.double_params;
}

std::string crs_name(const Georef& g) {
    const CrsInfo info = crs_info(g);
    if (!info.declared) return "no CRS";
    if (info.name.rfind("EPSG:", 0) == 0) return info.name;
    return info.name == "user-defined" ? "a user-defined CRS" : "'" + info.name + "'";
}

/// Where a raster with geotransform gt lies in the input's pixel grid (its pixel (0, 0)).
void place_on_lattice(const std::array<double, 6>& input, const std::array<double, 6>& gt, const std::string& path,
                      int& x0, int& y0) {
    const auto same_size = [](double a, double b) { return std::abs(a - b) <= 1e-9 * std::abs(a); };
    if (!same_size(input[1], gt[1]) || !same_size(input[5], gt[5]))
        throw Error(path + ": pixel size " + std::to_string(gt[1]) + " x " + std::to_string(gt[5]) +
                    " differs from the input's " + std::to_string(input[1]) + " x " + std::to_string(input[5]) +
                    ": the context must share the input's pixel grid");
    const double fx = (gt[0] - input[0]) / input[1], fy = (gt[3] - input[3]) / input[5];
    if (std::abs(fx - std::round(fx)) > kLatticeTolerance || std::abs(fy - std::round(fy)) > kLatticeTolerance)
        throw Error(path + ": origin is not a whole number of pixels from the input's (offset " + std::to_string(fx) +
                    ", " + std::to_string(fy) + " pixels): the context must share the input's pixel grid");
    if (std::abs(fx) > 1e9 || std::abs(fy) > 1e9) throw Error(path + ": too far from the input to be its context");
    x0 = int(std::lround(fx));
    y0 = int(std::lround(fy));
}

/// A context raster's CRS and geotransform against the input's.
void check_context(const Dem& h, const std::string& path, const Dem& input) {
    if (!same_crs(input.georef, h.georef))
        throw Error(path + ": CRS (" + crs_name(h.georef) + ") differs from the input's (" + crs_name(input.georef) + ")");
    if (!h.georef.geotransform) throw Error(path + ": no geotransform: cannot place it around the input");
}

/// The header of a GeoTIFF context raster, checked against the input.
Dem context_header(const std::string& path, const std::string& band, const Dem& input) {
    if (!io::has_tiff_signature(path)) throw Error(path + ": context rasters must be GeoTIFF tiles or a VRT of them");
    Dem h = io::open_tiff_raster(path, band, &input.georef).header;
    check_context(h, path, input);
    return h;
}

/// Whether two paths name one file. Only paths with the same file name are asked of the file
/// system: a 20 000-tile VRT or glob would otherwise cost two stat() calls per tile. Two names
/// of one file (a link) are then both read, which costs time, never a pixel: the input is
/// drawn last, over the same heights.
bool same_file(const std::string& a, const std::string& b) {
    if (fs::path(a).filename() != fs::path(b).filename()) return false;
    std::error_code ec;
    return fs::equivalent(a, b, ec);
}

void replace_value_by_nan(float* row, int count, double value) {
    const float v = float(value);
    for (int i = 0; i < count; ++i)
        if (row[i] == v) row[i] = kNaN;
}

}  // namespace

DemMosaic::DemMosaic(const std::string& input, const std::string& band, const std::vector<std::string>& context)
    : input_path_(input), peak_bytes_per_pixel_(io::kPeakBytesPerPixel) {
    io::require_regular_file(input);
    const bool tiff = io::has_tiff_signature(input);
    input_ = tiff ? io::open_tiff_raster(input, band).header : read_dem(input, band);
    if (!tiff) input_pixels_ = std::move(input_.heights);
    input_.heights.clear();
    const Georef& g = input_.georef;
    const bool earth = !g.ellipsoid || std::abs(g.ellipsoid->a - 6378137.0) < 50000.0;
    earth_bound_ = g.has_crs() && earth;
    if (!context.empty() && (!tiff || !g.geotransform || !g.has_crs()))
        throw Error(input + ": --context needs a georeferenced GeoTIFF input (a CRS and a geotransform) to place the context");
    for (const std::string& path : context) {
        io::require_regular_file(path);
        if (same_file(path, input)) continue;  // a glob of the tile folder holds the input too
        // A TIFF's first bytes say so: one open per tile of a glob (is_vrt would be another).
        std::optional<io::TiffProbe> probe = io::probe_tiff(path);
        if (!probe && io::is_vrt(path)) add_vrt(path, band);
        else add_tiff(path, band, probe ? &*probe : nullptr);
    }
    MosaicSource own;
    own.path = input;
    own.band = band;
    own.file_window = {0, 0, input_.width, input_.height};
    sources_.push_back(own);
    for (const MosaicSource& s : sources_) extent_ = window_union(extent_, {s.x0, s.y0, s.file_window.width, s.file_window.height});
}

void DemMosaic::add_tiff(const std::string& path, const std::string& band, const io::TiffProbe* probe) {
    MosaicSource s;
    s.path = path;
    s.band = band;
    // A tile whose GeoKeys are the input's, verbatim (the tiles of one folder), is placed from
    // its tags alone, and opened and checked in full only when a read meets it, as a VRT's
    // sources are: a job over a folder's glob then costs a few small reads per tile, not a
    // libtiff open (measured: a 900-tile glob 2.6x the 3x3 tiles' job, most of it those opens).
    // Any other tile is opened and checked now.
    const bool fits = probe && probe->width <= 0x7fffffffu && probe->height <= 0x7fffffffu;
    const auto gt = fits && probe->tags.same_geokeys(input_.georef.tags)
                        ? io::geotransform_of(probe->tags, input_.georef.pixel_is_point, path)
                        : std::nullopt;
    if (gt) {
        s.file_window = {0, 0, int(probe->width), int(probe->height)};
        place_on_lattice(*input_.georef.geotransform, *gt, path, s.x0, s.y0);
    } else {
        const Dem h = context_header(path, band, input_);
        s.file_window = {0, 0, h.width, h.height};
        place_on_lattice(*input_.georef.geotransform, *h.georef.geotransform, path, s.x0, s.y0);
    }
    sources_.push_back(s);
}

void DemMosaic::add_vrt(const std::string& path, const std::string& band) {
    io::VrtMosaic vrt = io::read_vrt(path, band);
    int vx = 0, vy = 0;
    place_on_lattice(*input_.georef.geotransform, vrt.geotransform, path, vx, vy);
    // The sources are parsed and checked when they are read: a continent-wide VRT costs a
    // scan and the tiles that a target's reach meets. A VRT alone takes the scan's vector as
    // it is (it has room for the input): 20 000 sources moved would be 3 MB of fresh memory.
    for (MosaicSource& s : vrt.sources) {
        s.x0 += vx;
        s.y0 += vy;
    }
    if (sources_.empty()) {
        sources_ = std::move(vrt.sources);
        return;
    }
    sources_.reserve(sources_.size() + vrt.sources.size() + 1);
    std::move(vrt.sources.begin(), vrt.sources.end(), std::back_inserter(sources_));
}

void DemMosaic::check_source(const Dem& header, const MosaicSource& s) const {
    check_context(header, s.path, input_);
    if (!PixelWindow{0, 0, header.width, header.height}.contains(s.file_window))
        throw Error(s.path + ": the VRT's SrcRect reaches beyond the file");
}

Dem DemMosaic::read(const PixelWindow& window) const {
    Dem d = input_;
    d.width = window.width;
    d.height = window.height;
    // A file read whole gets read_dem's checks of its claims (blocks inside the file, a
    // possible expansion) before anything of its size is allocated; the input first.
    const MosaicSource& in = sources_.back();
    std::optional<io::TiffRaster> input_tiff;  // opened once for the checks and the read
    if (input_pixels_.empty() && window.contains({in.x0, in.y0, input_.width, input_.height})) {
        input_tiff = io::open_tiff_raster(in.path, in.band);
        io::check_tiff_claims(input_tiff->tif.get(), input_tiff->layout, input_tiff->channel, in.path);
    }
    io::check_memory_for(input_path_ + " (the window read, with its context)", window.width, window.height,
                         io::kSplitWithSrcwin, peak_bytes_per_pixel_);
    d.heights.assign(window.pixel_count(), kNaN);
    d.georef = georef_of_window(input_.georef, window);
    // The decoder counts the samples it turns into NaN: when one file's pixels fill the whole
    // window, that is the window's count, and the pass that counts them again is saved.
    std::optional<std::size_t> decoded_nan;
    int parts = 0;
    for (const MosaicSource& pending : sources_) {
        const PixelWindow placed{pending.x0, pending.y0, pending.file_window.width, pending.file_window.height};
        const PixelWindow part = window_intersection(window, placed);
        if (part.empty()) continue;
        const bool is_input = &pending == &sources_.back();
        const MosaicSource s = io::parse_vrt_source(pending);
        if (pending.vrt && same_file(s.path, input_path_)) continue;  // the input supplies its own pixels
        ++parts;
        float* out = d.heights.data() + std::size_t(part.y0 - window.y0) * window.width + (part.x0 - window.x0);
        const int fx = s.file_window.x0 + part.x0 - s.x0, fy = s.file_window.y0 + part.y0 - s.y0;
        if (is_input && !input_pixels_.empty()) {
            for (int r = 0; r < part.height; ++r)
                std::copy_n(input_pixels_.data() + std::size_t(fy + r) * input_.width + fx, part.width,
                            out + std::size_t(r) * window.width);
        } else {
            if (!is_input) io::require_regular_file(s.path);  // a VRT's sources are first met here
            std::optional<io::TiffRaster> context_tiff;
            io::TiffRaster& t = !is_input    ? context_tiff.emplace(io::open_tiff_raster(s.path, s.band, &input_.georef))
                                : input_tiff ? *input_tiff
                                             : input_tiff.emplace(io::open_tiff_raster(s.path, s.band));
            if (!is_input) check_source(t.header, s);
            if (!is_input && part == placed && s.file_window == PixelWindow{0, 0, t.header.width, t.header.height})
                io::check_tiff_claims(t.tif.get(), t.layout, t.channel, s.path);
            const std::size_t nan =
                io::read_band_window(t.tif.get(), t.layout, t.channel, t.header.nodata, std::uint32_t(fx), std::uint32_t(fy),
                                     std::uint32_t(part.width), std::uint32_t(part.height), out, std::size_t(window.width), s.path);
            if (part == window && !s.extra_nodata) decoded_nan = nan;
        }
        if (s.extra_nodata)
            for (int r = 0; r < part.height; ++r) replace_value_by_nan(out + std::size_t(r) * window.width, part.width, *s.extra_nodata);
    }
    d.nodata_count = decoded_nan && parts == 1 ? *decoded_nan : count_nan(d.heights);
    return d;
}

std::size_t DemMosaic::sources_meeting(const PixelWindow& window) const {
    return std::size_t(std::count_if(sources_.begin(), sources_.end(), [&](const MosaicSource& s) {
        return !window_intersection(window, {s.x0, s.y0, s.file_window.width, s.file_window.height}).empty();
    }));
}

double DemMosaic::highest_height() const {
    double highest = -std::numeric_limits<double>::infinity();
    for (const MosaicSource& s : sources_) {
        const PixelWindow placed{s.x0, s.y0, s.file_window.width, s.file_window.height};
        const Dem part = read(placed);
        for (float h : part.heights)
            if (h > highest) highest = h;  // NaN compares false
    }
    return highest;
}

Georef georef_of_window(const Georef& georef, const PixelWindow& w) {
    Georef g = georef;
    if (!g.geotransform) return g;
    std::array<double, 6>& gt = *g.geotransform;
    gt[0] += w.x0 * gt[1] + w.y0 * gt[2];
    gt[3] += w.x0 * gt[4] + w.y0 * gt[5];
    // The model tags, as gdal_translate writes them: one tiepoint at raster (0, 0) (a pixel
    // centre for PixelIsPoint files), or the transformation's translation.
    const double half = g.pixel_is_point ? 0.5 : 0.0;
    if (!g.tags.transformation.empty() && g.tags.transformation.size() >= 16) {
        g.tags.transformation[3] = gt[0] + half * gt[1];
        g.tags.transformation[7] = gt[3] + half * gt[5];
    } else if (!g.tags.tiepoints.empty()) {
        g.tags.tiepoints = {0.0, 0.0, 0.0, gt[0] + half * gt[1], gt[3] + half * gt[5], 0.0};
    }
    return g;
}

PixelWindow window_from_projwin(const Georef& georef, double ulx, double uly, double lrx, double lry) {
    if (!georef.geotransform) throw UsageError("--projwin needs a georeferenced input (a geotransform)");
    const std::array<double, 6>& gt = *georef.geotransform;
    // gdal_translate: offsets rounded down (with a 0.001 pixel tolerance), sizes to nearest.
    const double c0 = (ulx - gt[0]) / gt[1], r0 = (uly - gt[3]) / gt[5];
    const double c1 = (lrx - gt[0]) / gt[1], r1 = (lry - gt[3]) / gt[5];
    const double x0 = std::floor(c0 + 0.001), y0 = std::floor(r0 + 0.001);
    const double w = std::floor(c1 - c0 + 0.5), h = std::floor(r1 - r0 + 0.5);
    if (!(std::abs(x0) < 2e9 && std::abs(y0) < 2e9 && w < 2e9 && h < 2e9)) throw UsageError("--projwin: window out of range");
    return {int(x0), int(y0), int(w), int(h)};
}

}  // namespace hillshadow
