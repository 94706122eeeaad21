// `hillshadow relief INPUT OUTPUT ...`: gdaldem hillshade's shading with exact cast shadows
// from the SMap. With --no-cast-shadows it reproduces `gdaldem hillshade` with the same
// options; gdaldem's single-dash spellings are accepted (see legacy_spellings.cpp).
#include <cmath>
#include <cstdio>
#include <memory>

#include "cli/commands.hpp"
#include "cli/common_options.hpp"
#include "cli/progress.hpp"
#include "cli/sun_options.hpp"
#include "hillshadow/error.hpp"
#include "hillshadow/hillshade.hpp"
#include "hillshadow/io.hpp"
#include "hillshadow/raster.hpp"
#include "hillshadow/shadow.hpp"
#include "hillshadow/tiles.hpp"
#include "io/raster_budget.hpp"

namespace hillshadow::cli {

namespace {

struct ReliefOptions : ShadingCommandOptions {
    std::string alg = "Horn";
    bool combined = false, multidirectional = false, igor = false, compute_edges = false;
    bool no_cast_shadows = false;
    double shadow_strength = 1.0;
};

ShadingMode mode_of(const ReliefOptions& o) {
    if (int(o.combined) + int(o.multidirectional) + int(o.igor) > 1)
        throw UsageError("--combined, --multidirectional and --igor exclude each other");
    if (o.combined) return ShadingMode::Combined;
    if (o.multidirectional) return ShadingMode::Multidirectional;
    if (o.igor) return ShadingMode::Igor;
    return ShadingMode::Plain;
}

/// gdaldem's shading parameters. The horizontal resolutions are the geotransform's, as gdaldem
/// takes them, except: a geographic DEM without -s gets ground metres (GeographicLib), since
/// gdaldem would mix degrees with metres; a raster without geotransform is taken as north-up
/// with --pixel-size (gdaldem's default geotransform has a positive y pixel size, i.e. it would
/// light such a raster from the south).
HillshadeParams shading_params(const Dem& dem, const ReliefOptions& o, const ResolvedSun& sun, const LightParams& lp) {
    HillshadeParams p;
    p.alg = o.alg == "ZevenbergenThorne" ? ShadingAlgorithm::ZevenbergenThorne : ShadingAlgorithm::Horn;
    p.mode = mode_of(o);
    p.azimuth_deg = sun.grid_azimuth_deg;
    p.altitude_deg = sun.altitude_deg;
    p.z_factor = o.light.z_factor;
    p.scale = o.light.scale.value_or(1.0);
    p.compute_edges = o.compute_edges;
    const bool geographic_metres = dem.georef.geographic && !o.light.scale;
    if (dem.georef.geotransform && !geographic_metres && o.input.pixel_size.empty()) {
        p.ewres = (*dem.georef.geotransform)[1];
        p.nsres = (*dem.georef.geotransform)[5];
    } else {
        p.ewres = lp.pixel_size_x;
        p.nsres = -lp.pixel_size_y;
    }
    return p;
}

/// The light parameters of every direction the shading mode uses.
std::vector<LightParams> lights_of(const ReliefOptions& o, const HillshadeParams& p, const LightParams& base) {
    std::vector<LightParams> out;
    if (o.no_cast_shadows) return out;
    for (const ShadingLight& l : shading_lights(p)) {
        LightParams lp = base;
        lp.azimuth_deg = l.azimuth_deg;
        lp.altitude_deg = l.altitude_deg;
        out.push_back(lp);
    }
    return out;
}

/// One exact cast-shadow mask of the target per light direction.
std::vector<std::vector<std::uint8_t>> cast_shadows(const ContextGrid& g, const ReliefOptions& o,
                                                    const std::vector<LightParams>& lights, Progress& progress) {
    std::vector<std::vector<std::uint8_t>> masks;
    if (lights.empty()) return masks;
    ShadowEngine engine(g.grid.heights, g.grid.width, g.grid.height, shadow_options(o.engine));
    for (std::size_t k = 0; k < lights.size(); ++k) {
        masks.emplace_back();
        engine.compute(canonical_light(lights[k]), g.target, masks.back());
        progress.callback()(double(k + 1) / double(lights.size() + 1));
    }
    return masks;
}

/// The shading of `target` (a window of the grid): gdaldem's 3x3 window takes the target's edge
/// pixels' neighbours from the grid around it, so a tile's edges shade as the same pixels of the
/// whole mosaic do.
template <typename T, typename Shade>
std::vector<T> shade_target(const std::vector<float>& grid, int gw, int gh, const PixelWindow& target,
                            const std::vector<std::vector<std::uint8_t>>& masks, Shade&& shade) {
    const PixelWindow all{0, 0, gw, gh};
    const PixelWindow area = window_intersection(window_grown(target, 1), all);
    const PixelWindow target_in_area{target.x0 - area.x0, target.y0 - area.y0, target.width, target.height};
    // The masks cover the target; the neighbours around it are shaded and then cut away.
    std::vector<std::vector<std::uint8_t>> area_masks;
    std::vector<const std::uint8_t*> shadows;
    for (const auto& m : masks) {
        if (area == target) {
            shadows.push_back(m.data());
            continue;
        }
        area_masks.emplace_back(area.pixel_count(), kMaskLit);
        paste_grid(m, target_in_area, area_masks.back(), area.width);
        shadows.push_back(area_masks.back().data());
    }
    const std::vector<float> heights = area == all ? std::vector<float>() : crop_grid(grid, gw, area);
    std::vector<T> shaded = shade(area == all ? grid : heights, area.width, area.height, shadows);
    return area == target ? shaded : crop_grid(shaded, area.width, target_in_area);
}

/// The relief of `target` (a window of the grid): float shading in 0..1 for EXR, else gdaldem's
/// Byte 1..255 with 0 = nodata.
OutputRaster relief_of(const std::vector<float>& grid, int gw, int gh, const PixelWindow& target, const ReliefOptions& o,
                       const HillshadeParams& p, const std::vector<std::vector<std::uint8_t>>& masks) {
    const int w = target.width, h = target.height;
    if (resolve_output_format(o.output.format, o.output.path) == OutputFormat::EXR)
        return OutputRaster::floats(w, h, shade_target<float>(grid, gw, gh, target, masks, [&](const auto& heights, int aw, int ah, const auto& s) {
                                        return hillshade_float(heights, aw, ah, p, s, o.shadow_strength);
                                    }));
    return OutputRaster::byte_band(w, h, shade_target<std::uint8_t>(grid, gw, gh, target, masks, [&](const auto& heights, int aw, int ah, const auto& s) {
                                       return hillshade_byte(heights, aw, ah, p, s, o.shadow_strength);
                                   }),
                                   0);
}

OutputRaster relief_raster(const ContextGrid& g, const ReliefOptions& o, const HillshadeParams& p,
                           const std::vector<std::vector<std::uint8_t>>& masks) {
    return relief_of(g.grid.heights, g.grid.width, g.grid.height, g.target, o, p, masks);
}

/// The relief on the real Earth: each frame's block shaded under its own sun (the frame
/// anchor's), with the real Earth's cast shadows, so that a block shades the same in a tile
/// and in its mosaic. ground_metres: the shading's resolutions are ground metres (a geographic
/// DEM), which are the frame's too.
OutputRaster earth_relief(const EarthShadows& e, const ReliefOptions& o, const HillshadeParams& p, bool ground_metres) {
    const ContextGrid& g = e.grid;
    OutputRaster out = relief_raster(g, o, p, {e.mask});  // every pixel is then overwritten
    for (const EarthFrame& f : e.frames) {
        const PixelWindow block{f.block.x0 - g.x0, f.block.y0 - g.y0, f.block.width, f.block.height};
        const PixelWindow in_target{block.x0 - g.target.x0, block.y0 - g.target.y0, block.width, block.height};
        HillshadeParams pf = p;
        pf.azimuth_deg = f.light.azimuth_deg;
        pf.altitude_deg = f.light.altitude_deg;
        if (ground_metres) {
            pf.ewres = f.light.pixel_size_x;
            pf.nsres = -f.light.pixel_size_y;
        }
        const OutputRaster part =
            relief_of(g.grid.heights, g.grid.width, g.grid.height, block, o, pf, {crop_grid(e.mask, g.target.width, in_target)});
        if (!out.bands_u8.empty()) paste_grid(part.bands_u8[0], in_target, out.bands_u8[0], g.target.width);
        else paste_grid(part.bands_f32[0], in_target, out.bands_f32[0], g.target.width);
    }
    return out;
}

int run_relief(const ReliefOptions& o) {
    // The four lights' masks of --multidirectional stay in hand until they are shaded together:
    // 8 bytes per pixel more than a mask's (peak RSS on 2048^2: 25.8 bytes, one light 19.0).
    const double peak = io::kPeakBytesPerPixel + (o.multidirectional ? 8.0 : 0.0);
    ShadingInput in = prepare_shading(o, /*default_light=*/true, peak);
    const HillshadeParams params = shading_params(in.target.dem, o, in.sun, in.light);
    const std::vector<LightParams> lights = lights_of(o, params, in.light);
    Progress progress(o.engine.quiet);
    // A sun from the clock: the real Earth's shadows and each frame's own sun for the shading;
    // a fixed light stays gdaldem's geometry.
    const std::optional<EarthSun> earth =
        in.sun.unix_seconds && lights.size() == 1 ? earth_sun(in.target.mosaic.input(), in.sun, o.sun, o.input, o.light)
                                                  : std::nullopt;
    if (earth) {
        const EarthShadows shadows = earth_cast_shadows(o, in, *earth, shadow_options(o.engine), /*margin=*/1);
        const OutputRaster raster = earth_relief(shadows, o, params, in.target.dem.georef.geographic);
        progress.finish();
        write_raster(o.output.path, raster, in.target.dem.georef, write_options(o.output));
        return 0;
    }
    const ContextGrid g = context_grid(in.target, lights, o.tiles, /*margin=*/1, o.sun.verbose);
    const auto masks = cast_shadows(g, o, lights, progress);
    const OutputRaster raster = relief_raster(g, o, params, masks);
    progress.finish();
    write_raster(o.output.path, raster, in.target.dem.georef, write_options(o.output));
    return 0;
}

}  // namespace

Command setup_relief(CLI::App& parent) {
    auto o = std::make_shared<ReliefOptions>();
    CLI::App* app = parent.add_subcommand(
        "relief", "Shaded relief as gdaldem hillshade, with exact cast shadows (Byte 1..255, 0 = nodata)");
    add_shading_command_options(app, *o);
    app->add_option("--alg", o->alg, "Slope algorithm (as gdaldem -alg)")
        ->capture_default_str()
        ->check(CLI::IsMember({"Horn", "ZevenbergenThorne"}));
    app->add_flag("--combined", o->combined, "Combined shading, slope and oblique (as gdaldem -combined)");
    app->add_flag("--multidirectional", o->multidirectional,
                  "Shading from four directions, weighted as gdaldem -multidirectional");
    app->add_flag("--igor", o->igor, "Igor's shading (as gdaldem -igor)");
    app->add_flag("--compute-edges", o->compute_edges, "Shade the edge pixels too (as gdaldem -compute_edges)");
    app->add_flag("--no-cast-shadows", o->no_cast_shadows, "Local shading only: the same as gdaldem hillshade");
    app->add_option("--shadow-strength", o->shadow_strength,
                    "How dark cast shadows are, 0 (none) .. 1 (no direct light)")
        ->capture_default_str()
        ->check(CLI::Range(0.0, 1.0));
    return {app, [o] { return run_relief(*o); }};
}

}  // namespace hillshadow::cli
