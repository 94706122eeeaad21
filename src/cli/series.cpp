// `hillshadow series INPUT --date YYYY-MM-DD --step DURATION ...`: the shadows of a day (or of
// every day of --date-range) every step, and per-pixel sun hours, first and last light, beam,
// and the sky's diffuse, reflected and global light; or, with --time, one instant's irradiances.
// Every product equals what composing `mask --time` at each sample gives.
#include <unistd.h>

#include <algorithm>
#include <map>
#include <set>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <memory>
#include <sstream>

#include "cli/commands.hpp"
#include "cli/common_options.hpp"
#include "cli/horizon_options.hpp"
#include "cli/series_plan.hpp"
#include "cli/sky_options.hpp"
#include "cli/sun_options.hpp"
#include "cli/tile_context.hpp"
#include "hillshadow/error.hpp"
#include "hillshadow/geodesy.hpp"
#include "hillshadow/horizon.hpp"
#include "hillshadow/io.hpp"
#include "hillshadow/irradiance.hpp"
#include "hillshadow/raster.hpp"
#include "hillshadow/series.hpp"
#include "hillshadow/vulkan.hpp"
#include "io/raster_budget.hpp"

namespace hillshadow::cli {

namespace {

struct SeriesOptions {
    InputOptions input;
    SunOptions sun;  ///< the place, refraction, delta T, -v (the instants come from the day)
    LightOptions light;
    EngineOptions engine;
    TileOptions tiles;
    OutputOptions output;  ///< --of and --co; the names come from --outdir or -o
    std::string date, date_range, tz, from, to, step, products = "sunhours,firstlight,lastlight";
    std::string time;             ///< --time: one instant instead of days
    bool products_given = false;  ///< --products on the command line (--time's default differs)
    std::string outdir, prefix;
    bool separate = false;
    double above_ground = 0.0;
    double linke = 3.0;
    std::string dni;  ///< a measured DNI series instead of the clear-sky model
    SkyOptions sky;   ///< the sky's light: diffuse, reflected, global
};

struct Wanted {
    bool masks = false;
    SeriesProducts products = none();
    static SeriesProducts none() {
        SeriesProducts p;
        p.sunhours = p.firstlight = p.lastlight = false;
        return p;
    }
};

Wanted parse_products(const std::string& list) {
    Wanted w;
    std::stringstream ss(list);
    for (std::string item; std::getline(ss, item, ',');) {
        if (item == "masks") w.masks = true;
        else if (item == "sunhours") w.products.sunhours = true;
        else if (item == "firstlight") w.products.firstlight = true;
        else if (item == "lastlight") w.products.lastlight = true;
        else if (item == "beam") w.products.beam = true;
        else if (item == "incidence") w.products.incidence = true;
        else if (item == "diffuse") w.products.diffuse = true;
        else if (item == "reflected") w.products.reflected = true;
        else if (item == "global") w.products.global = true;
        else throw UsageError("--products: unknown product '" + item +
                              "' (expected masks, sunhours, firstlight, lastlight, beam, incidence, diffuse, "
                              "reflected, global)");
    }
    return w;
}

/// Progress over the samples of the whole run: a bar with the count and an ETA on a terminal,
/// GDAL-style dots otherwise, nothing with -q.
class SeriesProgress {
public:
    SeriesProgress(bool quiet, int total) : quiet_(quiet), total_(total), tty_(isatty(2)), start_(Clock::now()) {}
    void step(int done) {
        if (quiet_ || total_ == 0) return;
        if (tty_) return bar(done);
        const int tick = done * 40 / total_;  // GDAL's 40 ticks: "0...10...20..."
        for (int t = printed_ + 1; t <= tick; ++t) std::fputs(t % 4 == 0 ? std::to_string(t * 100 / 40).c_str() : ".", stderr);
        printed_ = std::max(printed_, tick);
        if (done == total_) std::fputs(" - done.\n", stderr);
    }

private:
    using Clock = std::chrono::steady_clock;
    void bar(int done) {
        const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
        const double eta = done ? elapsed * (total_ - done) / done : 0;
        const int width = 30, filled = done * width / total_;
        std::fprintf(stderr, "\r[%s%s] %d/%d steps, ETA %.0f s ", std::string(filled, '#').c_str(),
                     std::string(width - filled, ' ').c_str(), done, total_, eta);
        if (done == total_) std::fputs("\n", stderr);
    }
    bool quiet_;
    int total_, printed_ = -1;
    bool tty_;
    Clock::time_point start_;
};

std::string output_prefix(const SeriesOptions& o) {
    if (!o.prefix.empty()) return o.prefix;
    return (std::filesystem::path(o.outdir) / std::filesystem::path(o.input.path).stem()).string();
}

/// The file name ending of the output format (--of, default GTiff).
std::string extension(const SeriesOptions& o) {
    switch (resolve_output_format(o.output.format, o.output.format.empty() ? "x.tif" : "")) {
        case OutputFormat::EXR: return ".exr";
        case OutputFormat::PNG: return ".png";
        default: return ".tif";
    }
}

/// Creates the folder the outputs go to (as mkdir -p) and checks it can be written.
void prepare_output_folder(const std::string& prefix, const std::string& first_output) {
    const std::filesystem::path folder = std::filesystem::path(prefix).parent_path();
    if (!folder.empty()) {
        // No test of existence first: parallel jobs of one batch (`parallel`, tiles.mk) create
        // the same folder at once, and between one job's test and its creation another's may
        // have made it (create_directories then makes nothing, an error-free false).
        std::error_code ec;
        std::filesystem::create_directories(folder, ec);
        if (ec) throw Error(folder.string() + ": cannot create the output folder: " + ec.message());
        if (!std::filesystem::is_directory(folder, ec)) throw Error(folder.string() + ": the output folder is not a folder");
    }
    check_output_writable(first_output);
}

WriteOptions writer(const SeriesOptions& o) { return write_options(o.output); }

/// The --separate file name part of each sample: its local clock time HHMM (HHMMSS when some
/// sample of the day is not on a whole minute), and the UTC offset too (HHMM+0300) where the
/// local clock repeats (a fall-back day). @exception UsageError  names that still coincide.
std::vector<std::string> separate_names(const DayPlan& day) {
    // sample_iso: YYYY-MM-DDTHH:MM:SS followed by Z or +hh:mm.
    bool seconds = false;
    for (const std::string& iso : day.sample_iso) seconds = seconds || iso.substr(17, 2) != "00";
    std::vector<std::string> names;
    for (const std::string& iso : day.sample_iso)
        names.push_back(iso.substr(11, 2) + iso.substr(14, 2) + (seconds ? iso.substr(17, 2) : ""));
    std::map<std::string, int> count;
    for (const std::string& n : names) ++count[n];
    for (std::size_t k = 0; k < names.size(); ++k) {
        if (count[names[k]] < 2) continue;
        std::string offset = day.sample_iso[k].substr(19);
        offset.erase(std::remove(offset.begin(), offset.end(), ':'), offset.end());
        names[k] += offset;
    }
    std::set<std::string> unique(names.begin(), names.end());
    if (unique.size() != names.size())
        throw UsageError("--separate: two samples of " + iso_date(day.date) + " would have the same file name");
    return names;
}

/// Sums of beam, incidence and the sky's products over the days of a --date-range.
class BeamTotals {
public:
    std::vector<double> beam_sum, normal_sum, diffuse_sum, reflected_sum;
    /// The first day's sums are taken over (+0.0 + x is x), so a single day costs no copy.
    void add(SeriesResult&& r) {
        add(beam_sum, std::move(r.beam_sum));
        add(normal_sum, std::move(r.normal_sum));
        add(diffuse_sum, std::move(r.diffuse_sum));
        add(reflected_sum, std::move(r.reflected_sum));
    }

private:
    static void add(std::vector<double>& total, std::vector<double>&& day) {
        if (total.empty()) {
            total = std::move(day);
            return;
        }
        for (std::size_t i = 0; i < day.size(); ++i) total[i] += day[i];
    }
};

/// What a product's band says it is: for one instant, its quantity, unit and time (a day's
/// products have no description).
std::string product_description(const std::string& name, const std::string& instant_iso) {
    if (instant_iso.empty()) return "";
    if (name == "incidence") return "cosine of the beam's incidence at " + instant_iso;
    return name + " irradiance, W/m2, at " + instant_iso;
}

/// One day's products into the batch (committed by the caller when every day is done).
void run_day(const ContextGrid& g, const Georef& georef, const SeriesOptions& o, const Wanted& w, const DayPlan& day,
             const std::string& prefix, SeriesProgress& progress, int& done, BeamTotals& totals, OutputBatch& batch) {
    ShadowOptions so = shadow_options(o.engine);
    so.above_ground = o.above_ground;
    const int width = g.target.width, height = g.target.height;
    const std::string ext = extension(o);
    OutputRaster masks = OutputRaster::bytes(width, height, {}, kMaskNodata);
    const std::vector<std::string> names = o.separate && w.masks ? separate_names(day) : std::vector<std::string>();
    const auto write_raster = [&](const std::string& path, const OutputRaster& raster, const Georef& gr,
                                  const WriteOptions& options) { batch.write_raster(path, raster, gr, options); };
    const auto on_mask = [&](int k, const std::vector<std::uint8_t>& mask) {
        if (!w.masks) return;
        if (o.separate) {
            OutputRaster one = OutputRaster::bytes(width, height, {mask}, kMaskNodata);
            one.band_descriptions.push_back(day.sample_iso[k]);
            write_raster(prefix + "_" + names[std::size_t(k)] + ext, one, georef, writer(o));
            return;
        }
        masks.bands_u8.push_back(mask);
        masks.band_descriptions.push_back(day.sample_iso[k]);
    };
    SeriesResult r = run_series(g.grid.heights, g.grid.width, g.grid.height, g.target, day.samples, w.products, so,
                                on_mask, [&](int, int) { progress.step(++done); });
    if (w.masks && !o.separate) {
        if (masks.bands_u8.empty()) warn(o.engine, iso_date(day.date) + ": no sample (" + day.window_note + "): no masks written");
        else write_raster(prefix + "_masks" + ext, masks, georef, writer(o));
    }
    // The products are handed over to the writer, not copied: 4 bytes a pixel each.
    const std::string instant_iso = o.time.empty() ? "" : day.sample_iso.front();
    const auto write_product = [&](bool wanted, const std::string& name, std::vector<float>& values) {
        if (!wanted) return;
        OutputRaster raster = OutputRaster::floats(width, height, std::move(values));
        if (const std::string d = product_description(name, instant_iso); !d.empty()) raster.band_descriptions.push_back(d);
        write_raster(prefix + "_" + name + ext, raster, georef, writer(o));
    };
    write_product(w.products.sunhours, "sunhours", r.sunhours);
    write_product(w.products.firstlight, "firstlight", r.firstlight);
    write_product(w.products.lastlight, "lastlight", r.lastlight);
    write_product(w.products.beam, "beam", r.beam);
    write_product(w.products.incidence, "incidence", r.incidence);
    write_product(w.products.diffuse, "diffuse", r.diffuse);
    write_product(w.products.reflected, "reflected", r.reflected);
    write_product(w.products.global, "global", r.global);
    totals.add(std::move(r));
}

/// NaN where the target's heights are nodata (a --date-range total).
void mark_nodata(const ContextGrid& g, std::vector<float>& values) {
    for (int r = 0; r < g.target.height; ++r)
        for (int c = 0; c < g.target.width; ++c)
            if (std::isnan(g.grid.heights[std::size_t(g.target.y0 + r) * g.grid.width + g.target.x0 + c]))
                values[std::size_t(r) * g.target.width + c] = std::numeric_limits<float>::quiet_NaN();
}

/// Every light of the run with the sun above the horizon: the context must hold what any of
/// them can reach.
std::vector<LightParams> lights_above_horizon(const std::vector<DayPlan>& days) {
    std::vector<LightParams> out;
    for (const DayPlan& d : days)
        for (const LightParams& lp : d.sample_params)
            if (lp.altitude_deg > 0) out.push_back(lp);
    return out;
}

/// The grid's pixels in the input grid.
PixelWindow grid_window(const ContextGrid& g) { return {g.x0, g.y0, g.grid.width, g.grid.height}; }

/// The memory check of a real-Earth run, once its frames are known: the grid (as every read
/// checks it) and the lowered heights its blocks hold besides (EarthDays::set_frames), 4 bytes
/// a pixel: what they surely hold, so that the check never refuses a run that fits (--dry-run
/// gives the most they may hold, kEarthBlockBytesPerPixel, for a scheduler's limit; a 3601²
/// tile with its 3x3 context held 187 Mpx in 1.9 GB all told, where 14 bytes would be 2.6).
void check_earth_memory(const std::string& path, const ContextGrid& grid, double bytes_per_pixel, std::size_t held) {
    const double needed = double(grid.grid.heights.size()) * bytes_per_pixel + double(held) * 4.0;
    io::check_bytes_for(path + " (the window read, with its context, and the real Earth's blocks)", needed,
                        io::kSplitWithSrcwin);
}

std::vector<CivilDate> dates_of(const SeriesOptions& o) {
    if (!o.date_range.empty()) return parse_date_range(o.date_range);
    const auto d = parse_date(o.date);
    if (!d) throw UsageError("--date '" + o.date + "': expected YYYY-MM-DD");
    return {*d};
}

/// The first file the run writes, for the up-front writability check.
std::string first_output(const std::string& prefix, const Wanted& w, const std::string& ext) {
    if (w.masks) return prefix + "_masks" + ext;
    if (w.products.sunhours) return prefix + "_sunhours" + ext;
    if (w.products.beam) return prefix + "_beam" + ext;
    if (w.products.incidence) return prefix + "_incidence" + ext;
    if (w.products.global) return prefix + "_global" + ext;
    if (w.products.diffuse) return prefix + "_diffuse" + ext;
    if (w.products.reflected) return prefix + "_reflected" + ext;
    return prefix + (w.products.firstlight ? "_firstlight" : "_lastlight") + ext;
}

/// What a series holds per pixel read, for the memory check: the shadow engine's (a mask's,
/// and 8 more: the canonical grid of a second octant and the mask in hand); 4 bytes per float
/// product; for beam or incidence the surface normals (24), the batched masks (8) and the
/// sums (8 each, twice over a date range); a day's masks in one file, 1 byte per sample, at
/// most one a step over 24 hours or the --from..--to window. Peak RSS measured on 2048^2 at
/// 10-minute steps, against this estimate: masks --separate 25.1 (28), sunhours 29.3 (32),
/// the default products 37.3 (40), sunhours,beam 72.4 (76), beam,incidence 76.4 (84) bytes.
double series_bytes_per_pixel(const Wanted& w, const DayWindow& window, bool separate, bool date_range) {
    const SeriesProducts& p = w.products;
    double bytes = io::kPeakBytesPerPixel + 8.0 + 4.0 * (int(p.sunhours) + int(p.firstlight) + int(p.lastlight));
    if (p.beam || p.incidence || p.any_sky()) {
        const int sums = 1 + int(p.incidence) + 2 * int(p.any_sky());
        bytes += 24.0 + 8.0 + 8.0 * sums * (date_range ? 2 : 1) + 4.0 * (int(p.beam) + int(p.incidence));
    }
    // The sky: each pixel's sky view, horizon band and albedo, and the sky's float products;
    // the sky view itself, computed first, holds what skyview does (cli/skyview.cpp) at most.
    if (p.any_sky()) {
        bytes += 12.0 + 4.0 * (int(p.diffuse) + int(p.reflected) + int(p.global));
        bytes = std::max(bytes, 100.0 + 12.0);
    }
    if (w.masks && !separate) {
        const double minutes = window.from_minutes && window.to_minutes ? double(*window.to_minutes - *window.from_minutes)
                                                                        : 24.0 * 60.0;
        bytes += std::floor(std::max(0.0, minutes) * 60.0 / window.step_seconds) + 1.0;
    }
    return bytes;
}

/// --date-range: the totals over every day of the products that add up (as PREFIX_<product>).
void write_range_totals(const ContextGrid& grid, const Georef& georef, const SeriesOptions& o, const Wanted& w,
                        const BeamTotals& totals, const std::string& prefix, OutputBatch& batch) {
    const auto total = [&](bool wanted, const char* name, std::vector<float> sum) {
        if (!wanted) return;
        mark_nodata(grid, sum);
        batch.write_raster(prefix + "_" + name + extension(o),
                           OutputRaster::floats(grid.target.width, grid.target.height, std::move(sum)), georef, writer(o));
    };
    const SeriesProducts& p = w.products;
    total(p.beam, "beam", {totals.beam_sum.begin(), totals.beam_sum.end()});
    if (p.incidence) total(true, "incidence", incidence_of(totals.beam_sum, totals.normal_sum));
    total(p.diffuse, "diffuse", {totals.diffuse_sum.begin(), totals.diffuse_sum.end()});
    total(p.reflected, "reflected", {totals.reflected_sum.begin(), totals.reflected_sum.end()});
    if (p.global) total(true, "global", global_of(totals.beam_sum, totals.diffuse_sum, totals.reflected_sum));
}

/// Where the run's light comes from (the clear sky, --dni or --irradiance): every sample's DNI,
/// the real Earth's at each height, and the sky's irradiances and model.
void set_up_light(Wanted& w, std::vector<DayPlan>& days, const SeriesOptions& o, const SunContext& sun, bool earth,
                  const Georef& input_georef) {
    const auto source = std::make_shared<const SkySource>(o.dni, o.sky.irradiance, o.linke, o.tz, sun.elevation_m);
    set_dni(days, *source);
    w.products.ground = sun.base;
    if (earth) {
        w.products.dni_at = earth_dni(source);
        w.products.metres_per_height_unit = 1.0 / height_units_per_metre(input_georef);
    }
    if (!w.products.any_sky()) return;
    w.products.sky_at = sky_at(source);
    w.products.sky_varies_with_height = earth && !source->measured_sky();
    w.products.diffuse_model = diffuse_model_of(o.sky.diffuse_model);
    report_closure(*source, sun, o.engine);
}

/// The sky view's horizons where the masks go: on the Vulkan device for --backend vulkan, and
/// for auto where there is a GPU (the same bits as the CPU's sweep either way).
HorizonEngine sky_engine(const EngineOptions& engine) {
    const Backend b = backend_from_name(engine.backend);
    if (b == Backend::Vulkan) return HorizonEngine::Vulkan;
    return b == Backend::Auto && vulkan_gpu_available() ? HorizonEngine::Vulkan : HorizonEngine::Sweep;
}

/// The target's sky view (skyview's skyfactor and the horizon band, from the --above-ground
/// height) and albedo: computed once, shared by every sample.
SkySurface sky_surface(const Target& target, const ContextGrid& grid, const SeriesOptions& o, const SunContext& sun,
                       const Georef* earth, SeriesProgress& progress) {
    SkyViewRequest r;
    r.directions = o.sky.directions;
    r.ground = sun.base;
    r.georef = earth;
    r.model = earth_model(o.sun);
    r.max_distance_m = o.tiles.max_distance.value_or(0.0);
    r.convergence_deg = sun.convergence_deg;
    r.sums = {false, false, true, true};  // what SkySurface holds
    HorizonOptions h;
    h.engine = sky_engine(o.engine);
    h.device = o.engine.device;
    h.threads = o.engine.threads;
    h.above_ground = o.above_ground;
    h.progress = [&](double f) { progress.step(int(f * o.sky.directions)); };
    const SkyView view = sky_view(grid.grid.heights, grid.grid.width, grid.grid.height, grid.x0, grid.y0, grid.target, r, h);
    const PixelWindow in_input{grid.x0 + grid.target.x0, grid.y0 + grid.target.y0, grid.target.width, grid.target.height};
    return {view.skyfactor(), view.horizon_band(),
            albedo_values(o.sky.albedo, target.mosaic.input().width, target.mosaic.input().height, in_input)};
}

/// --time's products: what one instant has (no hours, first or last light); the default is
/// global. @exception UsageError  a product of days.
Wanted instant_products(const SeriesOptions& o) {
    const Wanted w = parse_products(o.products_given ? o.products : "global");
    if (w.products.sunhours || w.products.firstlight || w.products.lastlight)
        throw UsageError("--time: sunhours, firstlight and lastlight need a day (--date); one instant gives masks, "
                         "beam, incidence, diffuse, reflected and global");
    return w;
}

int run_series_command(const SeriesOptions& o) {
    const bool instant = !o.time.empty();
    Wanted w = instant ? instant_products(o) : parse_products(o.products);
    if (w.products.any_sky() && !o.dni.empty())
        throw UsageError("diffuse, reflected and global need the sky's diffuse light: give --irradiance (ghi, dni, dhi) "
                         "or the clear sky, not --dni");
    // One instant: a day window of one sample (one mask at most in memory).
    const double instant_unix = instant ? parse_time(o.time, o.tz).unix_seconds : 0.0;
    const DayWindow window = instant ? DayWindow{86400.0, 0, 0} : parse_day_window(o.step, o.from, o.to);
    const std::vector<CivilDate> dates = instant ? std::vector<CivilDate>{} : dates_of(o);
    const bool several_days = dates.size() > 1;  // a date range: each day's files and the totals
    validate_creation_options(o.output.creation_options, resolve_output_format(o.output.format, "x" + extension(o)));
    const std::string prefix = output_prefix(o);
    prepare_output_folder(prefix, first_output(prefix, w, extension(o)));
    Target target =
        open_target(o.input, o.tiles, series_bytes_per_pixel(w, window, o.separate, several_days));
    SunContext sun = sun_context(target.dem, o.input, o.sun, o.light, o.engine, o.tz, "series");
    const std::optional<EarthDays> earth =
        earth_days(target.mosaic.input(), target.window, o.sun, o.input, o.light, sun.base, o.tiles.max_distance);
    if (earth && !(o.sun.lat && o.sun.lon)) sun.window_places = window_places(target.mosaic.input(), target.mosaic.extent());
    std::vector<DayPlan> days;
    int total = 0;
    if (instant) {
        days.push_back(plan_instant(instant_unix, sun));
        total = 1;
    }
    for (const CivilDate& d : dates) {
        days.push_back(plan_day(d, window.from_minutes, window.to_minutes, window.step_seconds, sun));
        total += int(days.back().samples.size());
        check_sample_count(std::size_t(total), o.step);
    }
    const bool sky = w.products.any_sky();
    const bool beam = w.products.beam || w.products.incidence || sky;
    if (beam) set_up_light(w, days, o, sun, earth.has_value(), target.mosaic.input().georef);
    // The surface normals of the target's edge pixels need their neighbours: one pixel more.
    // The sky view reads every direction's reach as well (skyview's, up to --max-distance).
    const double lowest = lowest_valid(target.dem.heights);
    const Georef input_georef = target.mosaic.input().georef;
    const std::vector<Direction> sky_dirs = sky ? sky_directions(o.sky.directions, sun.convergence_deg) : std::vector<Direction>{};
    const auto sky_reach = [&](PixelWindow w) {
        if (!sky) return w;
        return window_union(w, horizons_reach(target.window, sky_dirs, earth ? &input_georef : nullptr, earth_model(o.sun),
                                              sun.base, o.tiles.max_distance));
    };
    const std::vector<LightParams> lit = lights_above_horizon(days);
    const ContextGrid grid = context_grid(
        target,
        [&](double low, double highest) {
            return sky_reach(earth ? earth->region(days, low, highest) : reach_window(target.window, lit, o.tiles, low, highest));
        },
        o.tiles, beam ? 1 : 0, o.sun.verbose, [&](const PixelWindow& read, double low, double highest) {
            std::vector<DayPlan> planned = days;  // a dry run's frames, from the terrain bound
            return earth ? double(earth->set_frames(planned, read, low, highest)) * kEarthBlockBytesPerPixel : 0.0;
        });
    // The sky view counts a step per direction in the progress, before the samples.
    SeriesProgress progress(o.engine.quiet, total + (sky ? o.sky.directions : 0));
    int done = 0;
    SkySurface surface;
    if (sky) {
        surface = sky_surface(target, grid, o, sun, earth ? &input_georef : nullptr, progress);
        w.products.sky = &surface;
        done = o.sky.directions;
    }
    if (earth) {
        const std::size_t held = earth->set_frames(days, grid_window(grid), lowest, highest_valid(grid.grid.heights));
        check_earth_memory(o.input.path, grid, target.mosaic.peak_bytes_per_pixel(), held);
        if (o.sun.verbose)
            std::fprintf(stderr, "hillshadow: real Earth: the blocks hold %.2f Mpx of lowered regions besides the grid\n",
                         double(held) / 1e6);
    }
    BeamTotals totals;
    // All or nothing: every product of every day is renamed into place together, at the end.
    OutputBatch batch;
    for (const DayPlan& day : days) {
        const std::string day_prefix = several_days ? prefix + "_" + compact_date(day.date) : prefix;
        run_day(grid, target.dem.georef, o, w, day, day_prefix, progress, done, totals, batch);
    }
    if (several_days && beam) write_range_totals(grid, target.dem.georef, o, w, totals, prefix, batch);
    batch.commit();
    return 0;
}

}  // namespace

Command setup_series(CLI::App& parent) {
    auto o = std::make_shared<SeriesOptions>();
    CLI::App* app = parent.add_subcommand(
        "series", "Shadows over a day every step: masks, hours of direct sun, terrain sunrise and sunset, irradiation");
    add_input_options(app, o->input);
    auto* date = app->add_option("--date", o->date, "The day, YYYY-MM-DD (local to --tz)");
    auto* range = app->add_option("--date-range", o->date_range, "Every day FROM..TO (YYYY-MM-DD..YYYY-MM-DD)");
    date->excludes(range);
    auto* time = app->add_option("--time", o->time,
                                 "One instant instead of days, ISO 8601: 2026-06-21T08:30[:ss][Z|+hh:mm], or local with "
                                 "--tz: beam, incidence, diffuse, reflected, global in W/m2 (default products: global)");
    app->add_option("--tz", o->tz, "IANA time zone of the day, the clock times and --time (default: UTC)");
    auto* from = app->add_option("--from", o->from, "Start, local HH:MM (default: sunrise at the centre of the DEM or window)");
    auto* to = app->add_option("--to", o->to, "End, local HH:MM (default: sunset at the centre of the DEM or window)");
    auto* step = app->add_option("--step", o->step, "Time between samples: 10m, 15min, 1h, 90s (required with --date or --date-range)");
    auto* products = app->add_option("--products", o->products,
                                     "Comma-separated: masks, sunhours, firstlight, lastlight, beam, incidence, diffuse, "
                                     "reflected, global")
                         ->capture_default_str();
    auto* separate = app->add_flag("--separate", o->separate, "masks: one file per step, PREFIX_HHMM.tif, instead of one multi-band file");
    time->excludes(date)->excludes(range)->excludes(from)->excludes(to)->excludes(step)->excludes(separate);
    auto* outdir = app->add_option("--outdir", o->outdir, "Write DIR/<input stem>_<product>.tif (DIR is created when missing)");
    auto* prefix = app->add_option("-o,--prefix", o->prefix, "Write PREFIX_<product>.tif (its folder is created when missing)");
    outdir->excludes(prefix);
    add_above_ground_option(app, o->above_ground);
    app->add_option("--linke", o->linke, "The ESRA clear sky's Linke turbidity (beam, incidence and the sky's products)")
        ->check(CLI::Range(0.5, 10.0))
        ->capture_default_str();
    auto* dni = app->add_option("--dni", o->dni, "beam, incidence: measured DNI, a CSV of time,dni rows (ISO 8601, W/m2)")
                    ->check(CLI::ExistingFile);
    add_sky_options(app, o->sky, dni);
    add_place_options(app, o->sun);
    add_format_options(app, o->output);
    add_light_options(app, o->light);
    add_engine_options(app, o->engine);
    add_tile_options(app, o->tiles);
    app->callback([o, date, range, time, step, products, outdir, prefix] {
        if (time->count() + date->count() + range->count() == 0) throw CLI::RequiredError("--date, --date-range or --time");
        if (time->count() == 0 && step->count() == 0) throw CLI::RequiredError("--step");
        if (outdir->count() + prefix->count() == 0) throw CLI::RequiredError("--outdir or -o");
        o->products_given = products->count() > 0;
    });
    return {app, [o] { return run_series_command(*o); }};
}

}  // namespace hillshadow::cli
