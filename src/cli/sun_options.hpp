// The sun options shared by the shading subcommands: a direction (--azimuth true north,
// --grid-azimuth gdaldem's grid north, --altitude) or an instant (--time [--tz]) at a place
// (the DEM centre, or --lat/--lon), and their resolution into the grid azimuth and altitude
// that the light vector needs, which the library does (hillshadow/sun_resolution.hpp).
#pragma once

#include <CLI/CLI.hpp>

#include <optional>
#include <string>

#include "cli/common_options.hpp"
#include "cli/tile_context.hpp"
#include "hillshadow/earth.hpp"
#include "hillshadow/raster.hpp"
#include "hillshadow/sun.hpp"
#include "hillshadow/sun_resolution.hpp"

namespace hillshadow::cli {

struct SunOptions {
    std::optional<double> azimuth;       ///< true azimuth (grid azimuth for DEMs without CRS)
    std::optional<double> grid_azimuth;  ///< gdaldem's meaning
    std::optional<double> altitude;
    std::string time, tz;
    std::optional<double> lat, lon, convergence;
    double pressure_mbar = 1013.25;
    double temperature_c = 15.0;
    std::optional<double> delta_t_s;
    bool verbose = false;
    bool flat_earth = false;              ///< --flat-earth
    double refraction_coefficient = 0.0;  ///< --refraction-coefficient K
};

/// Registers the options: --azimuth (true north) and --grid-azimuth (grid north, gdaldem's -az);
/// no --az or --alt spelling, so that each spelling has one meaning.
void add_sun_options(CLI::App* app, SunOptions& sun);
/// The part every command with a sun has, series included: the place (--lat/--lon,
/// --convergence), refraction, delta T, -v.
void add_place_options(CLI::App* app, SunOptions& sun);
/// The part of those every terrain command has (horizon, skyview too): -v, --flat-earth,
/// --refraction-coefficient.
void add_earth_model_options(CLI::App* app, SunOptions& sun);

/// The library's request for these options (the instant parsed with --tz).
SunRequest sun_request(const SunOptions& sun);
Atmosphere atmosphere_of(const SunOptions& sun);

/// hillshadow::resolve_sun for the options, its warnings shown through `engine`, and with -v
/// the sun's spread over the DEM and the resolved direction on stderr.
ResolvedSun resolve_sun(const Dem& dem, const std::string& path, const SunOptions& sun,
                        const EngineOptions& engine, bool with_default);

/// The real Earth's model of the options.
EarthModel earth_model(const SunOptions& sun);

/// The real Earth's sun for a target under the resolved sun, or nullopt where the model is
/// flat: --flat-earth, a DEM whose CRS is not located, or gdaldem's units (-s, a forced
/// --pixel-size). A fixed light is seen from --lat/--lon, else from the input's centre.
std::optional<EarthSun> earth_sun(const Dem& dem, const ResolvedSun& resolved, const SunOptions& sun,
                                  const InputOptions& input, const LightOptions& light);
/// The same for a run whose instants come from the clock (series, points over days): the sun
/// of each instant is set per sample (EarthSun::unix_seconds); nullopt where the model is flat.
std::optional<EarthSun> earth_clock_sun(const Dem& dem, const SunOptions& sun, const InputOptions& input,
                                        const LightOptions& light);

/// The cast shadows of a shading command's target on the real Earth: the grid read around it
/// (its frames' regions, `margin` pixels more around the target) and the target's mask. With
/// Heights::Spent the grid's heights are left lowered (a mask needs nothing else of them).
enum class Heights { Kept, Spent };
struct EarthShadows {
    ContextGrid grid;
    std::vector<std::uint8_t> mask;
    std::vector<EarthFrame> frames;
};
struct ShadingCommandOptions;
struct ShadingInput;
EarthShadows earth_cast_shadows(const ShadingCommandOptions& o, ShadingInput& in, const EarthSun& sun,
                                const ShadowOptions& options, int margin, Heights heights = Heights::Kept);

/// -v: the frames' count and the sun's range over them, on stderr.
void report_frames(const std::vector<EarthFrame>& frames);

/// --above-ground METRES (mask, series, points): query points that far above the terrain.
void add_above_ground_option(CLI::App* app, double& metres);

/// The options every shading command (mask, relief) has, registered together.
struct ShadingCommandOptions {
    InputOptions input;
    OutputOptions output;
    SunOptions sun;
    LightOptions light;
    EngineOptions engine;
    TileOptions tiles;
};
void add_shading_command_options(CLI::App* app, ShadingCommandOptions& o);

/// What a shading command works on once its options are resolved against the target (the
/// input, or its --srcwin/--projwin window: the sun, the ground pixel size and the observer's
/// height are the target centre's): the output is checked first (nothing is computed for an
/// output that cannot be written).
struct ShadingInput {
    Target target;
    ResolvedSun sun;
    LightParams light;  ///< grid azimuth, altitude, ground pixel sizes, -z, -s
};
/// peak_bytes_per_pixel: as open_target's (default a mask's).
ShadingInput prepare_shading(const ShadingCommandOptions& o, bool default_light,
                             std::optional<double> peak_bytes_per_pixel = std::nullopt);

}  // namespace hillshadow::cli
