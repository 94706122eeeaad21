// Option groups shared by the shading subcommands, and their resolution against a DEM.
// CLI11 validators own the per-option rules (ranges, formats); cross-option rules that need
// the DEM (pixel size vs georeferencing) are checked here and raise UsageError.
#pragma once

#include <CLI/CLI.hpp>

#include <optional>
#include <string>
#include <vector>

#include "hillshadow/io.hpp"
#include "hillshadow/light.hpp"
#include "hillshadow/raster.hpp"
#include "hillshadow/shadow.hpp"

namespace hillshadow::cli {

struct InputOptions {
    std::string path;
    std::string band;        ///< "" = the only band
    std::string pixel_size;  ///< "X[,Y]", "" = from the georeferencing (or 1)
    bool force_pixel_size = false;
};

/// gdaldem's -z and -s.
struct LightOptions {
    double z_factor = 1.0;
    std::optional<double> scale;
};

struct OutputOptions {
    std::string path;
    std::string format;
    std::vector<std::string> creation_options;
};

struct EngineOptions {
    std::string backend = "smap";
    int threads = 0;
    int device = -1;
    bool quiet = false;
};

/// CLI11 validator: a finite number > 0.
const CLI::Validator& positive_number();

void add_input_options(CLI::App* app, InputOptions& in);
void add_output_options(CLI::App* app, OutputOptions& out);
/// --of and --co alone (commands that name their outputs themselves).
void add_format_options(CLI::App* app, OutputOptions& out);
void add_light_options(CLI::App* app, LightOptions& light);
void add_engine_options(CLI::App* app, EngineOptions& engine);
/// --threads N: the engine's threads and, from the moment it is parsed, every other parallel
/// step's (set_default_threads).
void add_threads_option(CLI::App* app, int& threads);

/// "hillshadow: warning: ..." on stderr, unless quiet.
void warn(const EngineOptions& engine, const std::string& message);

Backend backend_from_name(const std::string& name);

/// The engine options as the library takes them (no progress callback).
ShadowOptions shadow_options(const EngineOptions& engine);

/// Checks format, creation options and the target directory before any work is done.
void check_output(const OutputOptions& out);
WriteOptions write_options(const OutputOptions& out);

/// The light parameters for a DEM and a sun direction in grid terms: ground pixel sizes from
/// its georeferencing (geodesics through GeographicLib wherever the CRS can be located),
/// --pixel-size for rasters without, and gdaldem's -z and -s.
LightParams resolve_light(const Dem& dem, const InputOptions& in, const LightOptions& light,
                          const EngineOptions& engine, double grid_azimuth_deg, double altitude_deg);

}  // namespace hillshadow::cli
