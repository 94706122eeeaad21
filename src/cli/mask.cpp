// `hillshadow mask INPUT OUTPUT --azimuth DEG --altitude DEG ...`: the cast-shadow mask of one
// sun position. Output Byte: 1 = in shadow, 0 = sunlit, 255 = nodata (declared as nodata).
#include <cstdio>
#include <memory>

#include "cli/commands.hpp"
#include "cli/common_options.hpp"
#include "cli/progress.hpp"
#include "cli/sun_options.hpp"
#include "hillshadow/earth.hpp"
#include "hillshadow/io.hpp"
#include "hillshadow/raster.hpp"
#include "hillshadow/shadow.hpp"

namespace hillshadow::cli {

namespace {

int run_mask(const ShadingCommandOptions& o, double above_ground) {
    ShadingInput in = prepare_shading(o, /*default_light=*/false);
    Progress progress(o.engine.quiet);
    ShadowOptions options = shadow_options(o.engine);
    options.progress = progress.callback();
    options.above_ground = above_ground;
    if (const std::optional<EarthSun> sun = earth_sun(in.target.mosaic.input(), in.sun, o.sun, o.input, o.light)) {
        std::vector<std::uint8_t> mask = std::move(earth_cast_shadows(o, in, *sun, options, 0, Heights::Spent).mask);
        progress.finish();
        const OutputRaster raster =
            OutputRaster::byte_band(in.target.window.width, in.target.window.height, std::move(mask), kMaskNodata);
        write_raster(o.output.path, raster, in.target.dem.georef, write_options(o.output));
        return 0;
    }
    const CanonicalLight light = canonical_light(in.light);
    if (o.sun.verbose)
        std::fprintf(stderr, "hillshadow: light vector: Lu %.9f, s %.9f per step, octant%s%s%s\n", light.Lu, light.s,
                     light.octant.transpose ? " transpose" : "", light.octant.flip_u ? " flip-u" : "",
                     light.octant.flip_v ? " flip-v" : "");
    const ContextGrid g = context_grid(in.target, {in.light}, o.tiles, 0, o.sun.verbose);
    std::vector<std::uint8_t> mask;
    ShadowEngine(g.grid.heights, g.grid.width, g.grid.height, options).compute(light, g.target, mask);
    progress.finish();
    const OutputRaster raster = OutputRaster::byte_band(g.target.width, g.target.height, std::move(mask), kMaskNodata);
    write_raster(o.output.path, raster, in.target.dem.georef, write_options(o.output));
    return 0;
}

}  // namespace

Command setup_mask(CLI::App& parent) {
    auto options = std::make_shared<ShadingCommandOptions>();
    CLI::App* app = parent.add_subcommand(
        "mask", "Exact cast-shadow mask for one sun position: 1 = shadow, 0 = sunlit, 255 = nodata");
    add_shading_command_options(app, *options);
    auto above_ground = std::make_shared<double>(0.0);
    add_above_ground_option(app, *above_ground);
    return {app, [options, above_ground] { return run_mask(*options, *above_ground); }};
}

}  // namespace hillshadow::cli
