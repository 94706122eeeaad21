// `hillshadow points INPUT POINTS (--time T | --date D | --date-range R --step S) ...`: the
// shadow state of points (a CSV or GeoJSON) at an instant, or their sun hours, first and last
// light, beam and the sky's diffuse, reflected and global irradiation over a day, as a CSV or
// JSON lines table. At pixel centres at
// height 0 every value equals what `mask --time` and `series` give at that pixel.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <sstream>

#include "cli/commands.hpp"
#include "cli/common_options.hpp"
#include "cli/json.hpp"
#include "cli/point_placement.hpp"
#include "cli/series_plan.hpp"
#include "cli/sky_options.hpp"
#include "cli/sun_options.hpp"
#include "cli/table_output.hpp"
#include "cli/tile_context.hpp"
#include "hillshadow/error.hpp"
#include "hillshadow/geodesy.hpp"
#include "hillshadow/horizon.hpp"
#include "hillshadow/points.hpp"
#include "hillshadow/points_io.hpp"

namespace hillshadow::cli {

namespace {

struct PointsOptions {
    InputOptions input;
    std::string points_path;
    SunOptions sun;  ///< --time, --tz, the place
    LightOptions light;
    EngineOptions engine;
    std::string engine_name = "auto";
    std::string date, date_range, from, to, step;
    double above_ground = 0.0;
    double linke = 3.0;
    std::string dni;
    std::string output, format = "csv";
    bool timeline = false;
    bool products_given = false;
    std::string products = "sunhours,firstlight,lastlight,beam";
    SkyOptions sky;
};

/// The day columns of the table, in this order whatever the order of --products.
constexpr const char* kDayProducts[] = {"sunhours", "firstlight", "lastlight", "beam", "diffuse", "reflected", "global"};

/// --products: which of kDayProducts to write. @exception UsageError  an unknown name.
std::vector<bool> day_products(const std::string& list) {
    std::vector<bool> wanted(std::size(kDayProducts), false);
    std::stringstream ss(list);
    for (std::string item; std::getline(ss, item, ',');) {
        const auto it = std::find(std::begin(kDayProducts), std::end(kDayProducts), item);
        if (it == std::end(kDayProducts))
            throw UsageError("--products: unknown product '" + item +
                             "' (expected sunhours, firstlight, lastlight, beam, diffuse, reflected, global)");
        wanted[std::size_t(it - std::begin(kDayProducts))] = true;
    }
    return wanted;
}

/// One column of the table: its name and its text in a CSV and a JSON line.
struct Cell {
    std::string key, csv, json;
};
using Row = std::vector<Cell>;

std::string number_text(double v, int digits) {
    if (!std::isfinite(v)) return "";
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*g", digits, v);
    return buf;
}

Cell number_cell(const std::string& key, double v, int digits) {
    const std::string t = number_text(v, digits);
    return {key, t, t.empty() ? "null" : t};
}

Cell text_cell(const std::string& key, const std::string& s) { return {key, csv_quoted(s), json_quoted(s)}; }

const char* status_name(PointStatus s) {
    switch (s) {
        case PointStatus::Ok: return "ok";
        case PointStatus::Outside: return "outside";
        default: return "nodata";
    }
}

/// Float products: 9 digits give the float back exactly.
constexpr int kProductDigits = 9;
constexpr int kCoordinateDigits = 15;

Row point_cells(const PointRecord& r, const PlacedPoint& p, PointStatus status) {
    return {text_cell("id", r.id),
            number_cell("x", p.x, kCoordinateDigits),
            number_cell("y", p.y, kCoordinateDigits),
            number_cell("lon", p.lon, kCoordinateDigits),
            number_cell("lat", p.lat, kCoordinateDigits),
            number_cell("height", p.ground.above_ground, kCoordinateDigits),
            text_cell("status", status_name(status))};
}

/// The table, as CSV (a header row) or JSON lines; the timeline is one column per sample in a
/// CSV, one array in a JSON line.
class Table {
public:
    explicit Table(bool jsonl) : jsonl_(jsonl) {}
    void add(const Row& row, const std::vector<std::uint8_t>* timeline = nullptr,
             const std::vector<std::string>* timeline_names = nullptr) {
        if (jsonl_) return add_json(row, timeline);
        if (!header_done_) {
            for (std::size_t k = 0; k < row.size(); ++k) out_ << (k ? "," : "") << row[k].key;
            if (timeline_names)
                for (const std::string& n : *timeline_names) out_ << "," << n;
            out_ << "\n";
            header_done_ = true;
        }
        for (std::size_t k = 0; k < row.size(); ++k) out_ << (k ? "," : "") << row[k].csv;
        if (timeline)
            for (std::uint8_t s : *timeline) out_ << "," << state_text(s, "");
        out_ << "\n";
    }
    std::string str() const { return out_.str(); }

private:
    static std::string state_text(std::uint8_t s, const char* nodata) {
        return s == kMaskShadow ? "1" : s == kMaskLit ? "0" : nodata;
    }
    void add_json(const Row& row, const std::vector<std::uint8_t>* timeline) {
        out_ << "{";
        for (std::size_t k = 0; k < row.size(); ++k) out_ << (k ? ", " : "") << json_quoted(row[k].key) << ": " << row[k].json;
        if (timeline) {
            out_ << ", \"timeline\": [";
            for (std::size_t k = 0; k < timeline->size(); ++k) out_ << (k ? ", " : "") << state_text((*timeline)[k], "null");
            out_ << "]";
        }
        out_ << "}\n";
    }
    bool jsonl_;
    bool header_done_ = false;
    std::ostringstream out_;
};

std::vector<GroundPoint> ground_points(const std::vector<PlacedPoint>& placed) {
    std::vector<GroundPoint> g;
    for (const PlacedPoint& p : placed) g.push_back(p.ground);
    return g;
}

PointEngine point_engine(const std::string& name) {
    if (name == "raycast") return PointEngine::RayCast;
    if (name == "smap") return PointEngine::SMap;
    return PointEngine::Auto;
}

/// The shadow column of a state: 1 shadow, 0 lit, empty (null) for nodata.
Cell state_cell(std::uint8_t s) {
    if (s == kMaskNodata) return {"shadow", "", "null"};
    const std::string v = s == kMaskShadow ? "1" : "0";
    return {"shadow", v, v};
}

/// --time: one shadow state per point.
std::string run_instant(const PointsOptions& o, const Dem& dem, const PointFile& file,
                        const std::vector<PlacedPoint>& placed) {
    const ResolvedSun sun = resolve_sun(dem, o.input.path, o.sun, o.engine, /*with_default=*/false);
    const LightParams lp = resolve_light(dem, o.input, o.light, o.engine, sun.grid_azimuth_deg, sun.altitude_deg);
    const std::vector<GroundPoint> ground = ground_points(placed);
    PointShadowEngine engine(dem.heights, dem.width, dem.height, ground, shadow_options(o.engine),
                             point_engine(o.engine_name));
    std::vector<std::uint8_t> states;
    if (const std::optional<EarthSun> earth = earth_sun(dem, sun, o.sun, o.input, o.light)) {
        const std::vector<EarthFrame> frames =
            earth_frames(dem.georef, {0, 0, dem.width, dem.height}, *earth, earth_model(o.sun), lp,
                         lowest_valid(dem.heights), highest_valid(dem.heights));
        earth_point_states(dem.heights, dem.width, dem.height, 0, 0, ground, engine.status(), frames,
                           shadow_options(o.engine), engine.engine(), states);
    } else {
        engine.compute(canonical_light(lp), states);
    }
    Table table(o.format == "jsonl");
    for (std::size_t i = 0; i < placed.size(); ++i) {
        Row row = point_cells(file.points[i], placed[i], engine.status()[i]);
        row.push_back(state_cell(states[i]));
        table.add(row);
    }
    return table.str();
}

std::vector<CivilDate> dates_of(const PointsOptions& o) {
    if (!o.date_range.empty()) return parse_date_range(o.date_range);
    const auto d = parse_date(o.date);
    if (!d) throw UsageError("--date '" + o.date + "': expected YYYY-MM-DD");
    return {*d};
}

/// Bounds of a run, as series.

/// The days of --date / --date-range, or the one instant of --time with --products (a sample
/// weighing an hour: its sums are W/m2, as series --time's).
std::vector<DayPlan> plan_days(const PointsOptions& o, const SunContext& sun, const SkySource& source) {
    std::vector<DayPlan> days;
    if (!o.sun.time.empty()) {
        days.push_back(plan_instant(parse_time(o.sun.time, o.sun.tz).unix_seconds, sun));
        set_dni(days, source);
        return days;
    }
    const DayWindow window = parse_day_window(o.step, o.from, o.to);
    std::size_t total = 0;
    for (const CivilDate& d : dates_of(o)) {
        days.push_back(plan_day(d, window.from_minutes, window.to_minutes, window.step_seconds, sun));
        total += days.back().samples.size();
        check_sample_count(total, o.step);
    }
    set_dni(days, source);
    return days;
}

/// The points' sky view (from each point's own height, the nearest pixel's normal) and the
/// albedo under each point (its nearest pixel's).
SkySurface point_sky_surface(const PointsOptions& o, const Dem& dem, const std::vector<GroundPoint>& points,
                             const SunContext& sun, bool earth) {
    SkyViewRequest r;
    r.directions = o.sky.directions;
    r.ground = sun.base;
    r.georef = earth ? &dem.georef : nullptr;
    r.model = earth_model(o.sun);
    r.convergence_deg = sun.convergence_deg;
    r.sums = {false, false, true, true};  // what SkySurface holds
    HorizonOptions h;
    h.threads = o.engine.threads;
    const SkyView view = sky_view_at_points(dem.heights, dem.width, dem.height, points, r, h);
    const std::vector<float> albedo = albedo_values(o.sky.albedo, dem.width, dem.height, {0, 0, dem.width, dem.height});
    SkySurface s{view.skyfactor(), view.horizon_band(), {}};
    if (albedo.size() == 1) {
        s.albedo = albedo;
        return s;
    }
    for (const GroundPoint& p : points) {
        const int col = std::clamp(int(std::round(p.col)), 0, dem.width - 1), row = std::clamp(int(std::round(p.row)), 0, dem.height - 1);
        s.albedo.push_back(albedo[std::size_t(row) * std::size_t(dem.width) + std::size_t(col)]);
    }
    return s;
}

/// --date / --date-range: per point and day, the --products columns; --time with --products:
/// per point the instant, its shadow state and the products' irradiances (W/m2).
std::string run_days(const PointsOptions& o, const Dem& dem, const PointFile& file,
                     const std::vector<PlacedPoint>& placed) {
    SunContext sun = sun_context(dem, o.input, o.sun, o.light, o.engine, o.sun.tz, "points");
    const std::optional<EarthDays> earth =
        earth_days(dem, {0, 0, dem.width, dem.height}, o.sun, o.input, o.light, sun.base, std::nullopt);
    if (earth && !(o.sun.lat && o.sun.lon)) sun.window_places = window_places(dem, {0, 0, dem.width, dem.height});
    const auto source = std::make_shared<const SkySource>(o.dni, o.sky.irradiance, o.linke, o.sun.tz, sun.elevation_m);
    std::vector<DayPlan> days = plan_days(o, sun, *source);
    const std::vector<bool> wanted = day_products(o.products);
    // The real Earth's beam (each point's frame and height) and the sky's products.
    SeriesProducts products;
    products.ground = sun.base;
    if (earth) {
        products.dni_at = earth_dni(source);
        products.metres_per_height_unit = 1.0 / height_units_per_metre(dem.georef);
    }
    products.diffuse = wanted[4], products.reflected = wanted[5], products.global = wanted[6];
    const std::vector<GroundPoint> ground = ground_points(placed);
    SkySurface surface;
    if (products.any_sky()) {
        products.sky_at = sky_at(source);
        products.sky_varies_with_height = earth && !source->measured_sky();
        products.diffuse_model = diffuse_model_of(o.sky.diffuse_model);
        report_closure(*source, sun, o.engine);
        surface = point_sky_surface(o, dem, ground, sun, earth.has_value());
        products.sky = &surface;
    }
    if (earth) {
        const double lowest = lowest_valid(dem.heights), highest = highest_valid(dem.heights);
        for (DayPlan& d : days)
            for (SeriesSample& s : d.samples) s.frames = earth->frames_at(s.unix_seconds, lowest, highest);
    }
    if (o.timeline && days.size() > 1 && o.format == "csv")
        throw UsageError("--timeline with --date-range: use --format jsonl (each day has its own samples)");
    const PointShadowEngine probe(dem.heights, dem.width, dem.height, ground, shadow_options(o.engine), PointEngine::RayCast);
    Table table(o.format == "jsonl");
    const std::size_t n = placed.size();
    const bool instant = !o.sun.time.empty();
    for (const DayPlan& day : days) {
        if (day.samples.empty()) warn(o.engine, iso_date(day.date) + ": no sample (" + day.window_note + ")");
        const PointSeriesResult r =
            run_point_series(dem.heights, dem.width, dem.height, ground, day.samples, sun.base, shadow_options(o.engine),
                             point_engine(o.engine_name), o.timeline || instant, &products);
        const std::vector<double>* columns[] = {&r.sunhours, &r.firstlight, &r.lastlight, &r.beam,
                                                &r.diffuse, &r.reflected, &r.global};
        for (std::size_t i = 0; i < n; ++i) {
            Row row = point_cells(file.points[i], placed[i], probe.status()[i]);
            if (instant) {
                row.push_back(text_cell("time", day.sample_iso.front()));
                row.push_back(state_cell(r.timeline[i]));
            } else {
                row.push_back(text_cell("date", iso_date(day.date)));
            }
            for (std::size_t k = 0; k < wanted.size(); ++k)
                if (wanted[k]) row.push_back(number_cell(kDayProducts[k], (*columns[k])[i], kProductDigits));
            std::vector<std::uint8_t> timeline;
            if (o.timeline)
                for (std::size_t k = 0; k < day.samples.size(); ++k) timeline.push_back(r.timeline[k * n + i]);
            table.add(row, o.timeline ? &timeline : nullptr, o.timeline ? &day.sample_iso : nullptr);  // --time refuses --timeline
        }
    }
    return table.str();
}

int run_points_command(const PointsOptions& o) {
    const bool instant = !o.sun.time.empty();
    if (!instant && o.step.empty()) throw UsageError("--step is required with --date or --date-range");
    if (instant && (!o.step.empty() || o.timeline || !o.from.empty() || !o.to.empty()))
        throw UsageError("--step, --from, --to and --timeline go with --date or --date-range, not --time");
    if (instant && !o.products_given && (!o.dni.empty() || !o.sky.irradiance.empty()))
        throw UsageError("--time: --dni and --irradiance go with --products (beam, diffuse, reflected, global)");
    const std::vector<bool> wanted = day_products(o.products);
    if (instant && o.products_given && (wanted[0] || wanted[1] || wanted[2]))
        throw UsageError("--time: sunhours, firstlight and lastlight need a day (--date); one instant gives beam, "
                         "diffuse, reflected and global");
    if ((wanted[4] || wanted[5] || wanted[6]) && !o.dni.empty())
        throw UsageError("diffuse, reflected and global need the sky's diffuse light: give --irradiance (ghi, dni, dhi) "
                         "or the clear sky, not --dni");
    if (!o.output.empty() && o.output != "-") check_output_writable(o.output);
    const PointFile file = read_points(o.points_path);
    Target target = open_target(o.input, TileOptions{});
    const Dem& dem = target.dem;
    const std::vector<PlacedPoint> placed = place_points(dem, file, o.above_ground);
    // --time alone: the shadow states; with --products, the instant's irradiances too.
    const std::string text =
        instant && !o.products_given ? run_instant(o, dem, file, placed) : run_days(o, dem, file, placed);
    write_table(text, o.output);
    return 0;
}

}  // namespace

Command setup_points(CLI::App& parent) {
    auto o = std::make_shared<PointsOptions>();
    CLI::App* app = parent.add_subcommand(
        "points", "Shadow, sun hours, first and last light, beam and global irradiation at points of a CSV or GeoJSON");
    add_input_options(app, o->input);
    app->add_option("POINTS", o->points_path,
                    "Points: a CSV with x,y (the DEM's CRS) or lon,lat columns, or a GeoJSON of Points")
        ->required();
    auto* time = app->add_option("--time", o->sun.time,
                                 "Instant, ISO 8601: 2026-06-21T08:30[:ss][Z|+hh:mm], or local with --tz");
    auto* date = app->add_option("--date", o->date, "The day, YYYY-MM-DD (local to --tz)");
    auto* range = app->add_option("--date-range", o->date_range, "Every day FROM..TO (YYYY-MM-DD..YYYY-MM-DD)");
    time->excludes(date)->excludes(range);
    date->excludes(range);
    app->add_option("--tz", o->sun.tz, "IANA time zone of --time, the day and clock times (default: UTC)");
    app->add_option("--from", o->from, "Start, local HH:MM (default: sunrise at the centre of the DEM)");
    app->add_option("--to", o->to, "End, local HH:MM (default: sunset at the centre of the DEM)");
    app->add_option("--step", o->step, "Time between samples: 10m, 15min, 1h, 90s");
    app->add_flag("--timeline", o->timeline,
                  "Also the shadow state at every sample (CSV: one column per sample; JSON lines: an array)");
    add_above_ground_option(app, o->above_ground);
    app->add_option("--linke", o->linke, "The ESRA clear sky's Linke turbidity (beam and the sky's products)")
        ->check(CLI::Range(0.5, 10.0))
        ->capture_default_str();
    auto* dni = app->add_option("--dni", o->dni, "beam: measured DNI, a CSV of time,dni rows (ISO 8601, W/m2)")
                    ->check(CLI::ExistingFile);
    auto* products = app->add_option("--products", o->products,
                                     "Day columns, comma-separated: sunhours, firstlight, lastlight, beam, diffuse, "
                                     "reflected, global (written in that order); with --time: beam, diffuse, reflected, "
                                     "global, W/m2")
                         ->capture_default_str();
    add_sky_options(app, o->sky, dni);
    app->add_option("-o,--output", o->output, "Write the table to FILE (atomically) instead of standard output");
    app->add_option("--format", o->format, "Table format: csv or jsonl (JSON lines)")
        ->capture_default_str()
        ->check(CLI::IsMember({"csv", "jsonl"}));
    app->add_option("--engine", o->engine_name,
                    "auto (by the work), raycast (one ray per point) or smap (one SMap per sun position)")
        ->capture_default_str()
        ->check(CLI::IsMember({"auto", "raycast", "smap"}));
    add_place_options(app, o->sun);
    add_light_options(app, o->light);
    add_threads_option(app, o->engine.threads);
    app->add_flag("-q,--quiet", o->engine.quiet, "No warnings on stderr");
    app->callback([o, time, date, range, products] {
        if (time->count() + date->count() + range->count() == 0) throw CLI::RequiredError("--time, --date or --date-range");
        o->products_given = products->count() > 0;
    });
    return {app, [o] { return run_points_command(*o); }};
}

}  // namespace hillshadow::cli
