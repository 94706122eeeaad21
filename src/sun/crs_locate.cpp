// Which CRS a Georef declares, as a PROJ object: EPSG codes through PROJ's database, user-defined
// GeoKeys through libgeotiff (GTIFGetDefn, then GTIFGetProj4Defn), a compound CRS through its
// horizontal part. The file's own units (ProjLinearUnits, GeogAngularUnits, VerticalUnits)
// override the EPSG definition's, as GDAL reads them.
#include <geotiff/geo_normalize.h>
#include <geotiff/geo_simpletags.h>
#include <geotiff/geo_tiffp.h>
#include <geotiff/geotiff.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <list>
#include <mutex>
#include <sstream>
#include <utility>
#include <vector>

#include "sun/crs.hpp"
#include "sun/geokeys.hpp"
#include "sun/proj_objects.hpp"

namespace hillshadow::sun {
namespace {

bool is_code(const std::optional<int>& v) { return v && *v != 0 && *v != kUserDefined; }

// ---- What the Georef declares ----------------------------------------------------------------

/// What the keys (or, without keys, the Georef's interpreted fields) say about the CRS.
struct Declared {
    std::optional<int> model;      ///< GTModelType
    std::optional<int> pcs;        ///< ProjectedCSType (may be kUserDefined)
    std::optional<int> gcs;        ///< GeographicType (may be kUserDefined)
    std::optional<int> code_only;  ///< an EPSG code of a Georef without keys or model
    std::optional<int> vertical;   ///< VerticalCSType (may be kUserDefined)
    bool local = false;            ///< keys name a CRS but no model: GDAL's engineering (local) CRS

    bool any() const { return model || pcs || gcs || code_only || local; }
    bool projected() const { return model == kModelProjected || (!model && pcs); }
    bool geographic() const { return model == kModelGeographic || (!model && gcs); }
};

Declared declared(const Georef& g, const GeoKeys& keys) {
    Declared d{keys.code(kGTModelType), keys.code(kProjectedCSType), keys.code(kGeographicType), std::nullopt,
               keys.code(kVerticalCSType)};
    if (!d.model && (g.projected || g.geographic)) d.model = g.projected ? kModelProjected : kModelGeographic;
    // GDAL writes an engineering CRS as a citation and a linear unit, without GTModelType.
    d.local = !d.model && !d.pcs && !d.gcs && (keys.has(kGTCitation) || keys.has(kProjLinearUnits));
    if (!d.pcs && !d.gcs && g.epsg) {
        if (d.model == kModelProjected) d.pcs = g.epsg;
        else if (d.model == kModelGeographic) d.gcs = g.epsg;
        else d.code_only = g.epsg;
    }
    return d;
}

std::string declared_name(const Georef& g, const GeoKeys& keys, const Declared& d) {
    const std::optional<int> code = d.code_only ? d.code_only : d.projected() ? d.pcs : d.gcs;
    if (is_code(code)) {
        std::string name = "EPSG:" + std::to_string(*code);
        if (is_code(d.vertical)) name.append(1, '+').append(std::to_string(*d.vertical));
        return name;
    }
    if (!g.citation.empty()) return g.citation;
    for (int id : {kGTCitation, kPCSCitation, kGeogCitation})
        if (auto text = keys.text(id); text && !text->empty()) return *text;
    return "user-defined";
}

// ---- libgeotiff's reading of the keys -------------------------------------------------------

void ignore_geotiff_message(GTIF*, int, const char*, ...) {}

struct DefnFree {
    void operator()(GTIFDefn* d) const { GTIFFreeDefn(d); }
};
using Defn = std::unique_ptr<GTIFDefn, DefnFree>;

/// GTIFGetDefn over the tags in memory (libgeotiff's "simple tags"), its database lookups made
/// in `ctx`. Null when the keys define nothing.
Defn read_defn(PJ_CONTEXT* ctx, const GeoTiffTags& tags) {
    if (tags.key_directory.size() < 4) return nullptr;
    struct StFree {
        void operator()(ST_TIFF* st) const { ST_Destroy(st); }
    };
    struct GtifFree {
        void operator()(GTIF* g) const { GTIFFree(g); }
    };
    std::unique_ptr<ST_TIFF, StFree> st(ST_Create());
    auto directory = tags.key_directory;  // ST_SetKey copies; it takes non-const pointers
    auto doubles = tags.double_params;
    std::string ascii = tags.ascii_params;
    ST_SetKey(st.get(), 34735, int(directory.size()), STT_SHORT, directory.data());
    if (!doubles.empty()) ST_SetKey(st.get(), 34736, int(doubles.size()), STT_DOUBLE, doubles.data());
    if (!ascii.empty()) ST_SetKey(st.get(), 34737, 0, STT_ASCII, ascii.data());
    TIFFMethod methods;
    GTIFSetSimpleTagsMethods(&methods);
    std::unique_ptr<GTIF, GtifFree> gtif(GTIFNewWithMethodsEx(st.get(), &methods, ignore_geotiff_message, nullptr));
    if (!gtif) return nullptr;
    GTIFAttachPROJContext(gtif.get(), ctx);
    Defn defn(GTIFAllocDefn());
    if (!defn || !GTIFGetDefn(gtif.get(), defn.get()) || !defn->DefnSet) return nullptr;
    return defn;
}

std::optional<Ellipsoid> ellipsoid_of_code(PJ_CONTEXT* ctx, int code) {
    const std::string text = std::to_string(code);
    Pj e(proj_create_from_database(ctx, "EPSG", text.c_str(), PJ_CATEGORY_ELLIPSOID, 0, nullptr));
    double a = 0, b = 0, inverse_f = 0;
    int computed = 0;
    if (!e || !proj_ellipsoid_get_parameters(ctx, e.get(), &a, &b, &computed, &inverse_f) || !(a > 0))
        return std::nullopt;
    return Ellipsoid{a, inverse_f > 0 ? 1.0 / inverse_f : (a - b) / a};
}

/// The unit a key gives: an EPSG code through PROJ's database, or the size key (metres or
/// radians). nullopt when absent or not a unit of that kind.
std::optional<Unit> keyed_unit(PJ_CONTEXT* ctx, const GeoKeys& keys, int unit_key, int size_key, bool angular) {
    if (const auto code = keys.code(unit_key); is_code(code)) return epsg_unit(ctx, *code, angular);
    const auto size = keys.number(size_key);
    if (!size || !(*size > 0)) return std::nullopt;
    char text[48];
    std::snprintf(text, sizeof text, angular ? "%.12g rad" : "%.12g m", *size);
    return Unit{text, *size, angular};
}

std::optional<Unit> keyed_linear_unit(PJ_CONTEXT* ctx, const GeoKeys& keys, int unit_key, int size_key) {
    return keyed_unit(ctx, keys, unit_key, size_key, false);
}

std::optional<Unit> keyed_angular_unit(PJ_CONTEXT* ctx, const GeoKeys& keys) {
    return keyed_unit(ctx, keys, kGeogAngularUnits, kGeogAngularUnitSize, true);
}

std::optional<Ellipsoid> ellipsoid_from_axes(PJ_CONTEXT* ctx, const GeoKeys& keys) {
    const auto a = keys.number(kGeogSemiMajorAxis);
    if (!a || *a <= 0) return std::nullopt;
    const double unit = keyed_linear_unit(ctx, keys, kGeogLinearUnits, kGeogLinearUnitSize).value_or(Unit{}).si;
    if (auto inverse_f = keys.number(kGeogInvFlattening))
        return Ellipsoid{*a * unit, *inverse_f == 0 ? 0.0 : 1.0 / *inverse_f};
    if (auto b = keys.number(kGeogSemiMinorAxis)) return Ellipsoid{*a * unit, (*a - *b) / *a};
    return std::nullopt;
}

// ---- libgeotiff's PROJ definition, made exact -----------------------------------------------

std::string exact(double v) {
    char text[40];
    std::snprintf(text, sizeof text, "%.17g", v);
    return text;
}

std::vector<std::string> words(const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string w; in >> w;) out.push_back(w);
    return out;
}

/// The number a "+key=value" word prints, and how many decimals it has (-1: not a number).
std::pair<double, int> printed_number(const std::string& value) {
    char* end = nullptr;
    const double v = std::strtod(value.c_str(), &end);
    if (value.empty() || *end != '\0') return {0.0, -1};
    const auto dot = value.find('.');
    return {v, dot == std::string::npos ? 0 : int(value.size() - dot - 1)};
}

/// Ellipsoid words for PROJ: PROJ's own entry where the axes match one (for its name), else
/// the axes with full precision.
std::string ellipsoid_words(const Ellipsoid& e) {
    for (const PJ_ELLPS* l = proj_list_ellps(); l && l->id; ++l) {
        if (!l->major || !l->ell || std::strncmp(l->major, "a=", 2) != 0) continue;
        const double a = std::strtod(l->major + 2, nullptr);
        double b = 0;
        if (std::strncmp(l->ell, "rf=", 3) == 0) b = a * (1 - 1 / std::strtod(l->ell + 3, nullptr));
        else if (std::strncmp(l->ell, "b=", 2) == 0) b = std::strtod(l->ell + 2, nullptr);
        else continue;
        if (std::abs(a - e.a) < 1e-6 && std::abs(b - e.a * (1 - e.f)) < 1e-6) return std::string("+ellps=") + l->id;
    }
    if (e.f == 0) return "+R=" + exact(e.a);
    return "+a=" + exact(e.a) + " +rf=" + exact(1 / e.f);
}

/// libgeotiff's PROJ definition of `defn` (GTIFGetProj4Defn) with its numbers restored to full
/// precision: it prints angles with 9 decimals, lengths with 3 and scale factors with 6, so
/// each number it printed is replaced by the GTIFDefn value it is the rounding of. The
/// ellipsoid is `ellipsoid` (datum shifts are dropped: positions stay on the CRS's datum), and
/// a prime meridian other than Greenwich is added, which libgeotiff leaves out.
std::string exact_definition(GTIFDefn& defn, const Ellipsoid& ellipsoid) {
    char* text = GTIFGetProj4Defn(&defn);
    const std::string printed = text ? text : "";
    if (text) GTIFFreeMemory(text);
    std::vector<double> values(defn.ProjParm, defn.ProjParm + std::min(defn.nParms, MAX_GTIF_PROJPARMS));
    values.push_back(defn.UOMLengthInMeters);
    std::string out;
    bool has_pm = false;
    for (const std::string& w : words(printed)) {
        const auto eq = w.find('=');
        const std::string key = w.substr(0, eq);
        if (key == "+a" || key == "+b" || key == "+R" || key == "+rf" || key == "+ellps" || key == "+datum" ||
            key == "+towgs84" || key == "+nadgrids" || key == "+no_defs")
            continue;
        has_pm = has_pm || key == "+pm";
        std::string word = w;
        if (eq != std::string::npos) {
            const auto [v, decimals] = printed_number(w.substr(eq + 1));
            if (decimals > 0) {
                const double half_step = 0.5 * std::pow(10.0, -decimals) * (1 + 1e-9);
                std::optional<double> match;
                bool ambiguous = false;
                for (double c : values)
                    if (std::abs(c - v) <= half_step) {
                        ambiguous = ambiguous || (match && *match != c);
                        match = c;
                    }
                if (match && !ambiguous) word = key + "=" + exact(*match);
            }
        }
        out += word + " ";
    }
    out += ellipsoid_words(ellipsoid);
    if (!has_pm && defn.PMLongToGreenwich != 0) out += " +pm=" + exact(defn.PMLongToGreenwich);
    return out;
}

// ---- PROJ objects ---------------------------------------------------------------------------

Pj from_database(PJ_CONTEXT* ctx, int code) {
    const std::string text = std::to_string(code);
    return Pj(proj_create_from_database(ctx, "EPSG", text.c_str(), PJ_CATEGORY_CRS, 0, nullptr));
}

/// The horizontal CRS under a compound CRS (its vertical part in `vertical`) or a bound CRS.
Pj horizontal_part(PJ_CONTEXT* ctx, Pj crs, Pj* vertical) {
    for (int depth = 0; crs && depth < 4; ++depth) {
        const PJ_TYPE type = proj_get_type(crs.get());
        if (type == PJ_TYPE_COMPOUND_CRS) {
            if (vertical) vertical->reset(proj_crs_get_sub_crs(ctx, crs.get(), 1));
            crs.reset(proj_crs_get_sub_crs(ctx, crs.get(), 0));
        } else if (type == PJ_TYPE_BOUND_CRS) {
            crs.reset(proj_get_source_crs(ctx, crs.get()));
        } else {
            break;
        }
    }
    return crs;
}

bool locatable_type(PJ_TYPE t) {
    return t == PJ_TYPE_GEOGRAPHIC_2D_CRS || t == PJ_TYPE_GEOGRAPHIC_3D_CRS || t == PJ_TYPE_PROJECTED_CRS;
}

std::string type_name(PJ_TYPE t) {
    switch (t) {
        case PJ_TYPE_GEOCENTRIC_CRS: return "a geocentric CRS";
        case PJ_TYPE_VERTICAL_CRS: return "a vertical CRS";
        case PJ_TYPE_ENGINEERING_CRS: return "an engineering CRS";
        case PJ_TYPE_TEMPORAL_CRS: return "a temporal CRS";
        default: return "not a geographic or projected CRS";
    }
}

/// The conversion's name ("UTM zone 25S"), or its method's when it has none.
std::string conversion_name(PJ_CONTEXT* ctx, const PJ* crs) {
    Pj conversion(proj_crs_get_coordoperation(ctx, crs));
    if (!conversion) return "projection";
    std::string name = name_of(conversion.get());
    if (name.empty() || name == "unknown" || name == "unnamed") {
        const char* method = nullptr;
        if (proj_coordoperation_get_method_info(ctx, conversion.get(), &method, nullptr, nullptr) && method)
            name = method;
    }
    return name.empty() ? "projection" : name;
}

// ---- Outcomes -------------------------------------------------------------------------------

LocatedCrs fail(LocatedCrs out, std::string why) {
    out.crs.reset();
    out.why_not = std::move(why);
    return out;
}

struct Vertical {
    std::string name;  ///< PROJ's name of the vertical CRS, when there is one
    std::optional<Unit> unit;
};

/// The vertical CRS (VerticalCSTypeGeoKey, or the vertical part of a compound EPSG code) and
/// the heights' unit: VerticalUnitsGeoKey, else the vertical CRS's axis unit.
Vertical vertical_of(PJ_CONTEXT* ctx, const GeoKeys& keys, const Declared& d, const Pj& from_compound) {
    Vertical v;
    Pj crs;
    if (is_code(d.vertical)) crs = from_database(ctx, *d.vertical);
    const PJ* vertical = crs ? crs.get() : from_compound.get();
    if (vertical && proj_get_type(vertical) == PJ_TYPE_VERTICAL_CRS) {
        v.name = name_of(vertical);
        v.unit = axis_unit(ctx, vertical);
    }
    if (auto u = keyed_linear_unit(ctx, keys, kVerticalUnits, -1)) v.unit = u;
    return v;
}

/// An EPSG geographic or projected CRS from PROJ's database, with the file's unit override.
LocatedCrs by_code(LocatedCrs out, ProjContext ctx, const Georef& g, const GeoKeys& keys, const Declared& d,
                   int code) {
    PJ_CONTEXT* c = ctx.get();
    Pj from_compound;
    Pj crs = horizontal_part(c, from_database(c, code), &from_compound);
    const Vertical vertical = vertical_of(c, keys, d, from_compound);
    out.vertical = vertical.unit;
    if (!crs) return fail(std::move(out), "EPSG:" + std::to_string(code) + " is not in PROJ's database");
    const PJ_TYPE type = proj_get_type(crs.get());
    if (!locatable_type(type)) return fail(std::move(out), "EPSG:" + std::to_string(code) + " is " + type_name(type));
    const auto own = axis_unit(c, crs.get());
    if (!own) return fail(std::move(out), "PROJ gives no unit for the axes of EPSG:" + std::to_string(code));
    const bool geographic = type != PJ_TYPE_PROJECTED_CRS;
    std::optional<Unit> file_unit;
    if (!keys.empty()) {
        file_unit = geographic ? keyed_angular_unit(c, keys) : keyed_linear_unit(c, keys, kProjLinearUnits, kProjLinearUnitSize);
        const bool keyed = geographic ? keys.has(kGeogAngularUnits) || keys.has(kGeogAngularUnitSize)
                                      : keys.has(kProjLinearUnits) || keys.has(kProjLinearUnitSize);
        if (keyed && !file_unit)
            return fail(std::move(out), geographic ? "unsupported GeogAngularUnits" : "unsupported ProjLinearUnits");
    } else if (!geographic && g.linear_unit_m > 0 && g.linear_unit_m != 1.0) {
        file_unit = Unit{std::to_string(g.linear_unit_m) + " m", g.linear_unit_m, false};
    }
    out.horizontal = file_unit ? *file_unit : *own;
    const double scale = out.horizontal->si / own->si;
    const std::string label = out.name + " (" + name_of(crs.get()) + (vertical.name.empty() ? "" : " + " + vertical.name);
    std::string why;
    out.crs = make_crs(std::move(ctx), std::move(crs), scale,
                       [&](const std::string& ellipsoid) { return label + " on " + ellipsoid + ")"; }, why);
    if (!out.crs) return fail(std::move(out), why);
    return out;
}

/// A user-defined CRS: libgeotiff's GTIFDefn of the keys and its PROJ definition.
LocatedCrs by_keys(LocatedCrs out, ProjContext ctx, const Georef& g, const GeoKeys& keys, const Declared& d) {
    PJ_CONTEXT* c = ctx.get();
    out.vertical = vertical_of(c, keys, d, Pj()).unit;
    const bool projected = d.projected();
    Defn defn = read_defn(c, g.tags);
    if (!defn) return fail(std::move(out), "no GeoKeys define the user-defined CRS");
    // The ellipsoid: PROJ's database entry of its code, else the axis keys.
    std::optional<Ellipsoid> ellipsoid;
    std::string ellipsoid_label;
    if (is_code(std::optional<int>(defn->Ellipsoid))) {
        ellipsoid = ellipsoid_of_code(c, defn->Ellipsoid);
        const std::string code = std::to_string(defn->Ellipsoid);
        ellipsoid_label = name_of(Pj(proj_create_from_database(c, "EPSG", code.c_str(), PJ_CATEGORY_ELLIPSOID, 0, nullptr)).get());
    }
    if (!ellipsoid) ellipsoid = ellipsoid_from_axes(c, keys);
    if (!ellipsoid && defn->SemiMajor > 0)
        ellipsoid = Ellipsoid{defn->SemiMajor, (defn->SemiMajor - defn->SemiMinor) / defn->SemiMajor};
    const bool assumed = !ellipsoid;
    if (assumed) {
        if (projected) return fail(std::move(out), "the ellipsoid of the user-defined projection is not given");
        // Latitude and longitude locate the point whatever the ellipsoid; it only matters at the
        // 1e-3 level for ground distances, so an unnamed one is taken to be WGS 84.
        ellipsoid = Ellipsoid{};
    }
    if (projected && (defn->CTProjection == 0 || defn->CTProjection == kUserDefined)) {
        const auto projection = keys.code(kProjection);
        const std::string what = is_code(projection) ? "ProjectionGeoKey " + std::to_string(*projection)
                                                     : "no ProjCoordTransGeoKey";
        return fail(std::move(out), what + " is not a projection libgeotiff knows");
    }
    const std::string definition = exact_definition(*defn, *ellipsoid);
    if (definition.find("+proj=") == std::string::npos ||
        (projected && (definition.find("+proj=longlat") != std::string::npos ||
                       definition.find("+proj=latlong") != std::string::npos)))
        return fail(std::move(out), "unsupported projection (ProjCoordTransGeoKey " +
                                        std::to_string(keys.code(kProjCoordTrans).value_or(0)) + ")");
    Pj crs = horizontal_part(c, Pj(proj_create(c, (definition + " +type=crs").c_str())), nullptr);
    if (!crs || !locatable_type(proj_get_type(crs.get())))
        return fail(std::move(out), "invalid projection parameters (PROJ: " +
                                        (ctx.last_error().empty() ? "'" + definition + "'" : ctx.last_error()) + ")");
    const auto own = axis_unit(c, crs.get());
    if (!own) return fail(std::move(out), "PROJ gives no unit for the axes of '" + definition + "'");
    double scale = 1;
    if (projected) {
        out.horizontal = *own;
    } else {
        // libgeotiff's longlat definition is in degrees; the file's coordinates are in its unit.
        const auto unit = keyed_angular_unit(c, keys);
        if ((keys.has(kGeogAngularUnits) || keys.has(kGeogAngularUnitSize)) && !unit)
            return fail(std::move(out), "unsupported GeogAngularUnits");
        out.horizontal = unit ? *unit : *own;
        scale = out.horizontal->si / own->si;
    }
    const std::string tail = out.name == "user-defined" || out.name == "unknown" ? "" : " ('" + out.name + "')";
    // A ProjectionGeoKey code names the conversion ("UTM zone 25S") better than its method.
    std::string conversion;
    if (const auto code = keys.code(kProjection); is_code(code)) {
        const std::string text = std::to_string(*code);
        conversion = name_of(
            Pj(proj_create_from_database(c, "EPSG", text.c_str(), PJ_CATEGORY_COORDINATE_OPERATION, 0, nullptr)).get());
    }
    if (conversion.empty()) conversion = conversion_name(c, crs.get());
    const std::string what = projected ? "user-defined " + conversion : out.name + " geographic";
    std::string why;
    out.crs = make_crs(std::move(ctx), std::move(crs), scale,
                       [&](const std::string& proj_name) {
                           if (assumed) return what + " (ellipsoid unknown: WGS 84 assumed)";
                           return what + " on " + (ellipsoid_label.empty() ? proj_name : ellipsoid_label) +
                                  (projected ? tail : "");
                       },
                       why);
    if (!out.crs) return fail(std::move(out), why);
    return out;
}

LocatedCrs locate_uncached(const Georef& georef) {
    const GeoKeys keys(georef.tags);
    const Declared d = declared(georef, keys);
    LocatedCrs out;
    out.has_crs = d.any();
    ProjContext ctx;
    if (!out.has_crs) {
        out.vertical = vertical_of(ctx.get(), keys, d, Pj()).unit;
        out.name = "none";
        out.why_not = "the DEM has no CRS (geotransform only)";
        return out;
    }
    out.name = declared_name(georef, keys, d);
    out.vertical = vertical_of(ctx.get(), keys, d, Pj()).unit;
    if (d.code_only) return by_code(std::move(out), std::move(ctx), georef, keys, d, *d.code_only);
    if (d.local) {
        if (auto unit = keyed_linear_unit(ctx.get(), keys, kProjLinearUnits, kProjLinearUnitSize)) out.horizontal = unit;
        return fail(std::move(out), "an engineering (local) CRS has no latitude and longitude");
    }
    if (!d.projected() && !d.geographic())
        return fail(std::move(out), "unsupported GTModelTypeGeoKey " + std::to_string(*d.model));
    const std::optional<int> code = d.projected() ? d.pcs : d.gcs;
    if (is_code(code)) {
        LocatedCrs by_database = by_code(out, std::move(ctx), georef, keys, d, *code);
        // Some writers spell out an EPSG CRS's parameters too: they serve when PROJ lacks the code.
        if (by_database.crs || !keys.has(kProjCoordTrans)) return by_database;
        return by_keys(std::move(out), ProjContext(), georef, keys, d);
    }
    return by_keys(std::move(out), std::move(ctx), georef, keys, d);
}

/// The GeoKeys' identity: their directory and their values.
void add_tags(std::string& key, const GeoTiffTags& t) {
    const auto add = [&key](const void* data, std::size_t size) {
        key.append(static_cast<const char*>(data), size);
        key.push_back('|');
    };
    add(t.key_directory.data(), t.key_directory.size() * sizeof(std::uint16_t));
    add(t.double_params.data(), t.double_params.size() * sizeof(double));
    add(t.ascii_params.data(), t.ascii_params.size());
}

/// A Georef's identity for the cache: its keys and the interpreted fields that stand in for them.
std::string fingerprint(const Georef& g) {
    std::string key;
    add_tags(key, g.tags);
    const int flags[] = {g.geographic, g.projected, g.epsg.value_or(-1)};
    key.append(reinterpret_cast<const char*>(flags), sizeof flags);
    key.append(reinterpret_cast<const char*>(&g.linear_unit_m), sizeof g.linear_unit_m);
    key.append(g.citation);
    return key;
}

/// The answers for the last few keys: a run asks the same of one DEM's keys several times
/// (its file is opened once to plan the work and once to read it, and the light, the sun and
/// the output each locate its CRS), and each new PROJ context costs a database connection.
template <typename T>
class RecentAnswers {
public:
    template <typename Compute>
    T get(const std::string& key, Compute&& compute) {
        {
            const std::lock_guard<std::mutex> lock(mutex_);
            for (auto it = recent_.begin(); it != recent_.end(); ++it)
                if (it->first == key) {
                    recent_.splice(recent_.begin(), recent_, it);
                    return it->second;
                }
        }
        T answer = compute();
        const std::lock_guard<std::mutex> lock(mutex_);
        recent_.emplace_front(key, answer);
        if (recent_.size() > kKept) recent_.pop_back();
        return answer;
    }

private:
    static constexpr std::size_t kKept = 8;
    std::mutex mutex_;
    std::list<std::pair<std::string, T>> recent_;  // most recent first
};

DeclaredDatum declared_datum_uncached(const GeoTiffTags& tags) {
    DeclaredDatum out;
    ProjContext ctx;
    const Defn defn = read_defn(ctx.get(), tags);
    if (!defn) return out;
    const GeoKeys keys(tags);
    if (is_code(std::optional<int>(defn->Ellipsoid))) out.ellipsoid = ellipsoid_of_code(ctx.get(), defn->Ellipsoid);
    if (!out.ellipsoid) out.ellipsoid = ellipsoid_from_axes(ctx.get(), keys);
    if (!out.ellipsoid && defn->SemiMajor > 0)
        out.ellipsoid = Ellipsoid{defn->SemiMajor, (defn->SemiMajor - defn->SemiMinor) / defn->SemiMajor};
    if (defn->UOMLengthInMeters > 0) out.linear_unit_m = defn->UOMLengthInMeters;
    return out;
}

}  // namespace

LocatedCrs locate_crs(const Georef& georef) {
    static RecentAnswers<LocatedCrs> recent;
    return recent.get(fingerprint(georef), [&] { return locate_uncached(georef); });
}

DeclaredDatum declared_datum(const GeoTiffTags& tags) {
    static RecentAnswers<DeclaredDatum> recent;
    std::string key;
    add_tags(key, tags);
    return recent.get(key, [&] { return declared_datum_uncached(tags); });
}

}  // namespace hillshadow::sun
