// `hillshadow skyview INPUT OUTPUT [--products svf,openness,skyfactor] [--directions N]`: the
// sky-view factor, positive openness and the tilted surface's sky view factor from the exact
// horizons of N directions, one Float32 band per product.
#include <algorithm>
#include <memory>
#include <sstream>

#include "cli/commands.hpp"
#include "cli/horizon_options.hpp"
#include "cli/progress.hpp"
#include "hillshadow/error.hpp"
#include "hillshadow/io.hpp"

namespace hillshadow::cli {

namespace {

struct SkyviewOptions {
    TerrainCommandOptions terrain;
    std::string products = "svf,openness,skyfactor";
    int directions = 16;
};

std::vector<std::string> product_list(const std::string& text) {
    std::vector<std::string> out;
    std::stringstream ss(text);
    for (std::string p; std::getline(ss, p, ',');) {
        if (p != "svf" && p != "openness" && p != "skyfactor")
            throw UsageError("--products: unknown product '" + p + "' (svf, openness, skyfactor)");
        if (std::find(out.begin(), out.end(), p) != out.end())
            throw UsageError("--products: '" + p + "' is given twice");
        out.push_back(p);
    }
    if (out.empty()) throw UsageError("--products: name at least one of svf, openness, skyfactor");
    return out;
}

std::string description(const std::string& product, int directions) {
    const std::string n = " (" + std::to_string(directions) + " directions)";
    if (product == "svf") return "sky-view factor" + n;
    if (product == "openness") return "positive openness, degrees" + n;
    return "sky view factor of the tilted surface" + n;
}

int run_skyview(const SkyviewOptions& o) {
    const TerrainCommandOptions& t = o.terrain;
    const std::vector<std::string> products = product_list(o.products);
    check_output(t.output);
    const auto wanted = [&](const char* p) { return std::find(products.begin(), products.end(), p) != products.end(); };
    const SkySums sums{wanted("svf"), wanted("openness"), wanted("skyfactor"), false};
    // A pixel of neighbours around the target: the surface normals. Per pixel: the heights,
    // their canonical copy and pyramid, a direction's horizons, the normals and components
    // (doubles), about 58 bytes (measured on 2048^2 with --products svf: 70 bytes in all);
    // a double per sum of SkyView (skyfactor's two); and the output's bands.
    const double sum_arrays = double(products.size()) + (sums.skyfactor ? 1.0 : 0.0);
    HorizonRun run(t, 1, 64.0 + 8.0 * sum_arrays + 4.0 * double(products.size()));
    run.read_for(resolve_directions(run.dem(), t, {}, {}, o.directions));
    Progress progress(t.engine.quiet);
    HorizonOptions options = run.options(std::size_t(o.directions));
    options.progress = progress.callback();
    const SkyView view = run.sky_view(o.directions, sums, options);
    progress.finish();
    OutputRaster raster = OutputRaster::float_bands(run.window().width, run.window().height);
    for (const std::string& p : products) {
        raster.bands_f32.push_back(p == "svf" ? view.svf() : p == "openness" ? view.openness() : view.skyfactor());
        raster.band_descriptions.push_back(description(p, o.directions));
    }
    write_raster(t.output.path, raster, run.target_georef(), write_options(t.output));
    return 0;
}

}  // namespace

Command setup_skyview(CLI::App& parent) {
    auto o = std::make_shared<SkyviewOptions>();
    CLI::App* app = parent.add_subcommand(
        "skyview", "Sky-view factor, openness and the tilted surface's sky view from exact horizons");
    add_terrain_command_options(app, o->terrain);
    app->add_option("OUTPUT", o->terrain.output.path, "Output raster, one Float32 band per product (written atomically)")
        ->required();
    app->add_option("--products", o->products, "Comma-separated: svf, openness, skyfactor")->capture_default_str();
    app->add_option("--directions", o->directions, "Directions equally spaced clockwise from true north, the first at 0")
        ->check(CLI::Range(1, 3600))
        ->capture_default_str();
    return {app, [o] { return run_skyview(*o); }};
}

}  // namespace hillshadow::cli
