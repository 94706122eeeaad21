#include "cli/common_options.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "cli/commands.hpp"
#include "hillshadow/error.hpp"
#include "hillshadow/geodesy.hpp"
#include "hillshadow/version.hpp"

namespace hillshadow::cli {

namespace {

struct PixelSize {
    double x, y;
};

/// "X" or "X,Y", both finite and > 0; nullopt when malformed.
std::optional<PixelSize> parse_pixel_size(const std::string& text) {
    std::istringstream in(text);
    double x = 0, y = 0;
    char comma = 0;
    if (!(in >> x)) return std::nullopt;
    y = x;
    if (in >> comma && (comma != ',' || !(in >> y))) return std::nullopt;
    if (!in.eof() && !(in >> std::ws).eof()) return std::nullopt;
    if (!(std::isfinite(x) && std::isfinite(y) && x > 0 && y > 0)) return std::nullopt;
    return PixelSize{x, y};
}

const CLI::Validator kPixelSize(
    [](std::string& text) {
        return parse_pixel_size(text) ? std::string() : "expected X or X,Y with numbers > 0, got '" + text + "'";
    },
    "X[,Y]");

const CLI::Validator kPositive(
    [](std::string& text) {
        try {
            const double v = std::stod(text);
            if (std::isfinite(v) && v > 0) return std::string();
        } catch (const std::exception&) {
        }
        return "expected a number > 0, got '" + text + "'";
    },
    "NUMBER>0");

}  // namespace

const CLI::Validator& positive_number() { return kPositive; }

namespace {

std::string describe(const PixelSize& p) {
    std::ostringstream os;
    os << p.x << " x " << p.y;
    return os.str();
}

}  // namespace

void add_input_options(CLI::App* app, InputOptions& in) {
    // A missing input is an input error (exit 1, reported by the reader), not a usage error.
    app->add_option("INPUT", in.path, "Input DEM (GeoTIFF or OpenEXR)")->required();
    app->add_option("-b,--band", in.band,
                    "Band number (1-based) or EXR channel name; required when the input has several");
    app->add_option("--pixel-size", in.pixel_size,
                    "Ground pixel size X[,Y] in height units, for inputs without georeferencing (default 1)")
        ->check(kPixelSize);
    app->add_flag("--force-pixel-size", in.force_pixel_size,
                  "Let --pixel-size override the pixel size of a georeferenced input");
}

void add_output_options(CLI::App* app, OutputOptions& out) {
    app->add_option("OUTPUT", out.path, "Output raster (written atomically)")->required();
    add_format_options(app, out);
}

void add_format_options(CLI::App* app, OutputOptions& out) {
    app->add_option("--of", out.format, "Output format: GTiff, EXR or PNG (default: from the extension)")
        ->check(CLI::IsMember({"GTiff", "EXR", "PNG"}, CLI::ignore_case));
    app->add_option("--co", out.creation_options,
                    "GTiff creation option KEY=VALUE (COMPRESS, PREDICTOR, ZLEVEL, TILED, BLOCKXSIZE, "
                    "BLOCKYSIZE, BIGTIFF); repeatable")
        ->take_all()
        ->allow_extra_args(false);
}

void add_light_options(CLI::App* app, LightOptions& light) {
    app->add_option("-z", light.z_factor, "Vertical exaggeration (as gdaldem -z)")
        ->capture_default_str()
        ->check(kPositive);
    app->add_option("-s,--scale", light.scale,
                    "Vertical units per horizontal unit (as gdaldem -s); overrides the automatic value")
        ->check(kPositive);
}

void add_engine_options(CLI::App* app, EngineOptions& engine) {
    app->add_option("--backend", engine.backend,
                    "smap (exact, fast), smap-paper (the paper's plain links), brute (reference), "
                    "vulkan (GPU) or auto (a GPU when there is one)")
        ->capture_default_str()
        ->check(CLI::IsMember({"smap", "smap-paper", "brute", "vulkan", "auto"}));
    app->add_option("--device", engine.device, "Vulkan device index (see hillshadow devices; default: the best)")
        ->check(CLI::NonNegativeNumber);
    add_threads_option(app, engine.threads);
    app->add_flag("-q,--quiet", engine.quiet, "No progress and no warnings on stderr");
}

void add_threads_option(CLI::App* app, int& threads) {
    // Every step of the run takes the count, reading and writing included (the library's
    // default team size), not only the engine's passes: a batch that runs one job per core
    // with --threads 1 then has no job spilling onto the others' cores.
    app->add_option("--threads", threads, "Worker threads for every step (0 = all cores; at most 4 per core)")
        ->capture_default_str()
        ->check(CLI::Range(0, 4096))
        ->each([](const std::string& value) { set_default_threads(std::stoi(value)); });
}

void warn(const EngineOptions& engine, const std::string& message) {
    if (!engine.quiet) std::fprintf(stderr, "%s: warning: %s\n", kProgramName, message.c_str());
}

Backend backend_from_name(const std::string& name) {
    if (name == "brute") return Backend::Brute;
    if (name == "smap-paper") return Backend::SMapPaper;
    if (name == "vulkan") return Backend::Vulkan;
    if (name == "auto") return Backend::Auto;
    return Backend::SMap;
}

ShadowOptions shadow_options(const EngineOptions& engine) {
    ShadowOptions o;
    o.backend = backend_from_name(engine.backend);
    o.threads = engine.threads;
    o.device = engine.device;
    return o;
}

void check_output(const OutputOptions& out) {
    const OutputFormat format = resolve_output_format(out.format, out.path);
    validate_creation_options(out.creation_options, format);
    check_output_writable(out.path);
}

WriteOptions write_options(const OutputOptions& out) {
    WriteOptions w;
    w.format = out.format;
    w.creation_options = out.creation_options;
    w.software = std::string(kProgramName) + " " + kVersion;
    w.command_line = invocation();
    return w;
}

namespace {

/// gdaldem would shade a metre grid with -s 111120 without a word (a flat image); the DEM's
/// declared units say when -s belongs to the other kind of grid.
void warn_if_scale_contradicts(const Dem& dem, const InputOptions& in, const LightOptions& light,
                               const EngineOptions& engine) {
    if (!light.scale) return;
    const std::optional<std::string> why = scale_contradiction(dem.georef, *light.scale);
    if (!why) return;
    char given[32];
    std::snprintf(given, sizeof given, "%g", *light.scale);
    warn(engine, std::string("-s ") + given + " contradicts '" + in.path + "': " + *why);
}

}  // namespace

LightParams resolve_light(const Dem& dem, const InputOptions& in, const LightOptions& light,
                          const EngineOptions& engine, double grid_azimuth_deg, double altitude_deg) {
    LightParams p;
    p.azimuth_deg = grid_azimuth_deg;
    p.altitude_deg = altitude_deg;
    p.z_factor = light.z_factor;
    p.scale = light.scale.value_or(1.0);

    const std::optional<PixelSize> given = in.pixel_size.empty() ? std::nullopt : parse_pixel_size(in.pixel_size);
    warn_if_scale_contradicts(dem, in, light, engine);
    if (dem.georef.geotransform) {
        const auto& gt = *dem.georef.geotransform;
        PixelSize own{std::abs(gt[1]), std::abs(gt[5])};
        // Without -s: ground lengths (geodesics wherever the CRS can be located). With -s:
        // gdaldem's meaning, the geotransform's own units (degrees for geographic DEMs).
        // Heights in another unit than the pixel sizes (feet over ground metres): the scale is
        // height units per pixel-size unit, since the ray's rise is in raw height units.
        if (!light.scale) {
            const GroundPixelSize g = ground_pixel_size(dem);
            own = {g.x, g.y};
            p.scale = height_units_per_pixel_unit(dem);
        }
        if (given && !in.force_pixel_size)
            throw UsageError("'" + in.path + "' is georeferenced (pixel size " + describe(own) +
                             "); --pixel-size would override it: add --force-pixel-size to do so");
        const PixelSize use = given ? *given : own;
        p.pixel_size_x = use.x;
        p.pixel_size_y = use.y;
        return p;
    }
    if (!given)
        warn(engine, "'" + in.path + "' has no georeferencing: assuming square pixels of 1 height unit "
                     "(give --pixel-size X[,Y])");
    const PixelSize use = given.value_or(PixelSize{1.0, 1.0});
    p.pixel_size_x = use.x;
    p.pixel_size_y = use.y;
    return p;
}

}  // namespace hillshadow::cli
