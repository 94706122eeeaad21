// `hillshadow mask INPUT OUTPUT --azimuth DEG --altitude DEG ...`: the cast-shadow mask of one
// sun position. Output Byte: 1 = in shadow, 0 = sunlit, 255 = nodata (declared as nodata).
#include <cstdio>
#include <memory>

#include "cli/commands.hpp"
#include "cli/common_options.hpp"
#include "cli/progress.hpp"
#include "cli/sun_options.hpp"
#include "hillshadow/io.hpp"
#include "hillshadow/raster.hpp"
#include "hillshadow/shadow.hpp"

namespace hillshadow::cli {

namespace {

struct MaskOptions {
    InputOptions input;
    OutputOptions output;
    SunOptions sun;
    LightOptions light;
    EngineOptions engine;
};

int run_mask(const MaskOptions& o) {
    check_output(o.output);
    const Dem dem = read_dem(o.input.path, o.input.band);
    const ResolvedSun sun = resolve_sun(dem, o.input.path, o.sun, o.engine, /*with_default=*/false);
    const CanonicalLight light = canonical_light(
        resolve_light(dem, o.input, o.light, o.engine, sun.grid_azimuth_deg, sun.altitude_deg));
    if (o.sun.verbose)
        std::fprintf(stderr, "hillshadow: light vector: Lu %.9f, s %.9f per step, octant%s%s%s\n", light.Lu, light.s,
                     light.octant.transpose ? " transpose" : "", light.octant.flip_u ? " flip-u" : "",
                     light.octant.flip_v ? " flip-v" : "");

    Progress progress(o.engine.quiet);
    ShadowOptions options = shadow_options(o.engine);
    options.progress = progress.callback();
    OutputRaster raster;
    raster.width = dem.width;
    raster.height = dem.height;
    raster.type = SampleType::UInt8;
    raster.bands_u8.push_back(shadow_mask(dem.heights, dem.width, dem.height, light, options));
    raster.nodata = kMaskNodata;
    progress.finish();
    write_raster(o.output.path, raster, dem.georef, write_options(o.output));
    return 0;
}

}  // namespace

Command setup_mask(CLI::App& parent) {
    auto options = std::make_shared<MaskOptions>();
    CLI::App* app = parent.add_subcommand(
        "mask", "Exact cast-shadow mask for one sun position: 1 = shadow, 0 = sunlit, 255 = nodata");
    add_input_options(app, options->input);
    add_output_options(app, options->output);
    add_sun_options(app, options->sun);
    add_light_options(app, options->light);
    add_engine_options(app, options->engine);
    return {app, [options] { return run_mask(*options); }};
}

}  // namespace hillshadow::cli
