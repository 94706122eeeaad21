// Which CRS a Georef declares, read from its GeoKeys: geographic CRSs, the EPSG UTM/UPS and Web
// Mercator codes, and user-defined projections described by their GeoKey parameters.
#include <cmath>
#include <cstdio>
#include <exception>
#include <stdexcept>

#include "io/epsg_tables.hpp"
#include "sun/crs.hpp"
#include "sun/geokeys.hpp"

namespace hillshadow::sun {
namespace {

constexpr double kDegreesPerRadian = 180.0 / 3.14159265358979323846;

// GeoTIFF's ProjCoordTransGeoKey values that the model implements.
constexpr int kCtTransverseMercator = 1;
constexpr int kCtLambertConic2SP = 8;
constexpr int kCtLambertConic1SP = 9;
constexpr int kCtPolarStereographic = 15;

bool in_range(int v, int first, int last) { return v >= first && v <= last; }

bool is_code(const std::optional<int>& v) { return v && *v != 0 && *v != kUserDefined; }

/// What the keys (or, without keys, the Georef's interpreted fields) say about the CRS.
struct Declared {
    std::optional<int> model;  ///< GTModelType
    std::optional<int> pcs;    ///< ProjectedCSType (may be kUserDefined)
    std::optional<int> gcs;    ///< GeographicType (may be kUserDefined)
};

Declared declared(const Georef& g, const GeoKeys& keys) {
    Declared d{keys.code(kGTModelType), keys.code(kProjectedCSType), keys.code(kGeographicType)};
    if (!d.model && (g.projected || g.geographic))
        d.model = g.projected ? kModelProjected : kModelGeographic;
    if (!d.pcs && !d.gcs && g.epsg) {
        // Without keys, a code is geographic when the Georef says so or when it is a known GCS.
        const bool gcs = g.geographic || (!g.projected && io::ellipsoid_of_geographic_crs(*g.epsg));
        (gcs ? d.gcs : d.pcs) = *g.epsg;
    }
    return d;
}

std::string name_of(const Georef& g, const GeoKeys& keys, const Declared& d) {
    const bool projected = d.model == kModelProjected || (!d.model && d.pcs);
    const std::optional<int> code = projected ? d.pcs : d.gcs;
    if (is_code(code)) return "EPSG:" + std::to_string(*code);
    if (!g.citation.empty()) return g.citation;
    for (int id : {kGTCitation, kPCSCitation, kGeogCitation})
        if (auto text = keys.text(id); text && !text->empty()) return *text;
    return "user-defined";
}

// ---- Units and the ellipsoid ---------------------------------------------------------------

std::optional<double> metres_per_unit(const GeoKeys& keys, int unit_key, int size_key) {
    const auto code = keys.code(unit_key);
    if (is_code(code)) return io::metres_per_linear_unit(*code);
    return keys.number(size_key);
}

/// Degrees per GeogAngularUnits (which also measure the projections' angular parameters).
std::optional<double> angular_unit_deg(const GeoKeys& keys) {
    const auto code = keys.code(kGeogAngularUnits);
    if (!code || *code == 9102 || *code == 9122) return 1.0;  // degree, "degree (supplier)"
    switch (*code) {
        case 9101: return kDegreesPerRadian;
        case 9103: return 1.0 / 60.0;    // arc-minute
        case 9104: return 1.0 / 3600.0;  // arc-second
        case 9105: return 0.9;           // grad
        default: break;
    }
    if (auto radians = keys.number(kGeogAngularUnitSize)) return *radians * kDegreesPerRadian;
    return std::nullopt;
}

std::optional<Ellipsoid> ellipsoid_from_axes(const GeoKeys& keys) {
    const auto a = keys.number(kGeogSemiMajorAxis);
    if (!a || *a <= 0) return std::nullopt;
    const double unit = metres_per_unit(keys, kGeogLinearUnits, kGeogLinearUnitSize).value_or(1.0);
    if (auto inverse_f = keys.number(kGeogInvFlattening))
        return Ellipsoid{*a * unit, *inverse_f == 0 ? 0.0 : 1.0 / *inverse_f};
    if (auto b = keys.number(kGeogSemiMinorAxis)) return Ellipsoid{*a * unit, (*a - *b) / *a};
    return std::nullopt;
}

std::optional<Ellipsoid> ellipsoid_of(const Georef& g, const GeoKeys& keys, const Declared& d) {
    if (g.ellipsoid) return g.ellipsoid;
    if (auto code = keys.code(kGeogEllipsoid); is_code(code))
        if (auto e = io::ellipsoid_of_ellipsoid_code(*code)) return e;
    // The classic EPSG datum codes are their geographic CRS's code + 2000 (6326 <-> 4326).
    if (auto datum = keys.code(kGeogGeodeticDatum); datum && in_range(*datum, 6000, 6999))
        if (auto e = io::ellipsoid_of_geographic_crs(*datum - 2000)) return e;
    if (is_code(d.gcs))
        if (auto e = io::ellipsoid_of_geographic_crs(*d.gcs)) return e;
    return ellipsoid_from_axes(keys);
}

// ---- Outcomes -------------------------------------------------------------------------------

LocatedCrs fail(LocatedCrs out, std::string why) {
    out.crs.reset();
    out.why_not = std::move(why);
    return out;
}

LocatedCrs succeed(LocatedCrs out, std::unique_ptr<const Crs> crs) {
    out.crs = std::move(crs);
    out.why_not.clear();
    return out;
}

// ---- Geographic -----------------------------------------------------------------------------

std::optional<double> prime_meridian_deg(const GeoKeys& keys, double unit_deg) {
    if (auto lon = keys.number(kGeogPrimeMeridianLong)) return *lon * unit_deg;
    const auto code = keys.code(kGeogPrimeMeridian);
    if (!code || *code == 8901) return 0.0;  // Greenwich
    return std::nullopt;
}

LocatedCrs geographic(LocatedCrs out, const Georef& g, const GeoKeys& keys, const Declared& d) {
    const auto unit = angular_unit_deg(keys);
    if (!unit) return fail(std::move(out), "unsupported GeogAngularUnits");
    const auto pm = prime_meridian_deg(keys, *unit);
    if (!pm) return fail(std::move(out), "unsupported prime meridian");
    // Latitude and longitude locate the point whatever the ellipsoid; it only matters at the
    // 1e-3 level for ground distances, so an unnamed one is taken to be WGS 84.
    const auto e = ellipsoid_of(g, keys, d);
    const std::string description =
        out.name + " geographic" + (e ? " on " + ellipsoid_name(*e) : " (ellipsoid unknown: WGS 84 assumed)");
    return succeed(std::move(out), make_geographic(e.value_or(Ellipsoid{}), *unit, *pm, description));
}

// ---- EPSG projected codes -------------------------------------------------------------------

Ellipsoid wgs84() { return Ellipsoid{}; }
Ellipsoid grs80() { return Ellipsoid{6378137.0, 1.0 / 298.257222101}; }

struct UtmFamily {
    int first_code, last_code, first_zone;
    bool north;
    bool grs80;
    const char* datum;
};

// Only codes that EPSG defines as UTM zones: neighbouring codes are other projections.
constexpr UtmFamily kUtmFamilies[] = {
    {32601, 32660, 1, true, false, "WGS 84"},       {32701, 32760, 1, false, false, "WGS 84"},
    {25828, 25838, 28, true, true, "ETRS89"},       {26901, 26923, 1, true, true, "NAD83"},
    {31965, 31976, 11, true, true, "SIRGAS 2000"},  {31977, 31985, 17, false, true, "SIRGAS 2000"},
};

std::string utm_name(int zone, bool north) {
    return "UTM zone " + std::to_string(zone) + (north ? "N" : "S");
}

LocatedCrs epsg_projected(LocatedCrs out, int code, double unit_m) {
    const std::string prefix = out.name + " (";
    if (code == 3857) return succeed(std::move(out), make_web_mercator(prefix + "WGS 84 / Pseudo-Mercator)"));
    if (code == 32661 || code == 32761) {
        const bool north = code == 32661;
        return succeed(std::move(out), make_ups(wgs84(), north, unit_m,
                                                prefix + "UPS " + (north ? "North" : "South") + " on WGS 84)"));
    }
    for (const UtmFamily& f : kUtmFamilies) {
        if (!in_range(code, f.first_code, f.last_code)) continue;
        const int zone = f.first_zone + code - f.first_code;
        const Ellipsoid e = f.grs80 ? grs80() : wgs84();
        const std::string d = prefix + f.datum + " / " + utm_name(zone, f.north) + " on " + ellipsoid_name(e) + ")";
        return succeed(std::move(out), make_utm(e, zone, f.north, unit_m, d));
    }
    return fail(std::move(out), "projected CRS code " + std::to_string(code) + " is not one hillshadow knows");
}

// ---- User-defined projections ---------------------------------------------------------------

std::string number_text(double v) {
    char text[40];
    std::snprintf(text, sizeof text, "%.10g", v);
    return text;
}

/// The GeoTIFF parameters common to the methods, each read from the first key present among
/// those that writers use for it. Angles become degrees, false coordinates metres.
ProjectionParams read_params(const GeoKeys& keys, double unit_deg, double unit_m,
                             std::initializer_list<int> lat_keys, std::initializer_list<int> lon_keys,
                             std::initializer_list<int> easting_keys,
                             std::initializer_list<int> northing_keys) {
    ProjectionParams p;
    p.lat0 = keys.first_number(lat_keys).value_or(0.0) * unit_deg;
    p.lon0 = keys.first_number(lon_keys).value_or(0.0) * unit_deg;
    p.k0 = keys.first_number({kProjScaleAtNatOrigin, kProjScaleAtCenter}).value_or(1.0);
    p.false_easting = keys.first_number(easting_keys).value_or(0.0) * unit_m;
    p.false_northing = keys.first_number(northing_keys).value_or(0.0) * unit_m;
    p.unit_m = unit_m;
    return p;
}

std::string describe(const std::string& method, const ProjectionParams& p, const Ellipsoid& e) {
    return "user-defined " + method + " lat0=" + number_text(p.lat0) + " lon0=" + number_text(p.lon0) + " k0=" +
           number_text(p.k0) + " FE=" + number_text(p.false_easting) + " m FN=" +
           number_text(p.false_northing) + " m on " + ellipsoid_name(e);
}

std::unique_ptr<const Crs> by_method(int method, const GeoKeys& keys, const Ellipsoid& e,
                                     double unit_deg, double unit_m, const std::string& tail) {
    switch (method) {
        case kCtTransverseMercator: {
            const auto p = read_params(keys, unit_deg, unit_m, {kProjNatOriginLat, kProjFalseOriginLat},
                                       {kProjNatOriginLong, kProjCenterLong, kProjFalseOriginLong},
                                       {kProjFalseEasting, kProjFalseOriginEasting, kProjCenterEasting},
                                       {kProjFalseNorthing, kProjFalseOriginNorthing, kProjCenterNorthing});
            return make_transverse_mercator(e, p, describe("Transverse Mercator", p, e) + tail);
        }
        case kCtLambertConic1SP: {
            const auto p = read_params(keys, unit_deg, unit_m, {kProjNatOriginLat, kProjFalseOriginLat},
                                       {kProjNatOriginLong, kProjCenterLong, kProjFalseOriginLong},
                                       {kProjFalseEasting, kProjFalseOriginEasting},
                                       {kProjFalseNorthing, kProjFalseOriginNorthing});
            return make_lcc_1sp(e, p, describe("Lambert Conformal Conic 1SP", p, e) + tail);
        }
        case kCtLambertConic2SP: {
            const auto p = read_params(keys, unit_deg, unit_m, {kProjFalseOriginLat, kProjNatOriginLat},
                                       {kProjFalseOriginLong, kProjNatOriginLong, kProjCenterLong},
                                       {kProjFalseOriginEasting, kProjFalseEasting},
                                       {kProjFalseOriginNorthing, kProjFalseNorthing});
            const auto lat1 = keys.number(kProjStdParallel1), lat2 = keys.number(kProjStdParallel2);
            if (!lat1) throw std::runtime_error("no ProjStdParallel1GeoKey");
            const double s1 = *lat1 * unit_deg, s2 = lat2.value_or(*lat1) * unit_deg;
            return make_lcc_2sp(e, s1, s2, p,
                                describe("Lambert Conformal Conic 2SP lat1=" + number_text(s1) +
                                         " lat2=" + number_text(s2), p, e) + tail);
        }
        case kCtPolarStereographic: {
            const auto p = read_params(keys, unit_deg, unit_m, {kProjNatOriginLat, kProjStdParallel1},
                                       {kProjStraightVertPoleLong, kProjNatOriginLong, kProjCenterLong},
                                       {kProjFalseEasting, kProjFalseOriginEasting},
                                       {kProjFalseNorthing, kProjFalseOriginNorthing});
            // A latitude of origin off the pole is GDAL's way of writing variant B: it is then
            // the latitude of true scale.
            const bool at_pole = std::abs(std::abs(p.lat0) - 90.0) < 1e-9;
            const std::optional<double> true_scale = at_pole ? std::nullopt : std::optional(p.lat0);
            return make_polar_stereographic(e, p.lat0 >= 0, true_scale, p,
                                            describe("Polar Stereographic", p, e) + tail);
        }
        default: return nullptr;
    }
}

std::optional<std::pair<int, bool>> utm_projection_code(const std::optional<int>& code) {
    if (!code) return std::nullopt;
    if (in_range(*code, 16001, 16060)) return std::pair{*code - 16000, true};
    if (in_range(*code, 16101, 16160)) return std::pair{*code - 16100, false};
    return std::nullopt;
}

LocatedCrs user_defined(LocatedCrs out, const Georef& g, const GeoKeys& keys, const Declared& d,
                        double unit_m) {
    const auto e = ellipsoid_of(g, keys, d);
    if (!e) return fail(std::move(out), "the ellipsoid of the user-defined projection is not given");
    const auto unit_deg = angular_unit_deg(keys);
    if (!unit_deg) return fail(std::move(out), "unsupported GeogAngularUnits");
    const std::string tail = out.name == "user-defined" ? "" : " ('" + out.name + "')";
    const auto projection = keys.code(kProjection);
    if (const auto utm = utm_projection_code(projection))
        return succeed(std::move(out), make_utm(*e, utm->first, utm->second, unit_m,
                                                "user-defined " + utm_name(utm->first, utm->second) +
                                                    " on " + ellipsoid_name(*e) + tail));
    const auto method = keys.code(kProjCoordTrans);
    if (!method) {
        const std::string what = is_code(projection) ? "ProjectionGeoKey " + std::to_string(*projection)
                                                     : "no ProjCoordTransGeoKey";
        return fail(std::move(out), what + " is not a projection hillshadow knows");
    }
    auto crs = by_method(*method, keys, *e, *unit_deg, unit_m, tail);
    if (!crs) return fail(std::move(out), "unsupported projection (ProjCoordTransGeoKey " +
                                              std::to_string(*method) + ")");
    return succeed(std::move(out), std::move(crs));
}

LocatedCrs projected(LocatedCrs out, const Georef& g, const GeoKeys& keys, const Declared& d) {
    const bool unit_keyed = keys.has(kProjLinearUnits) || keys.has(kProjLinearUnitSize);
    const auto unit_m = unit_keyed ? metres_per_unit(keys, kProjLinearUnits, kProjLinearUnitSize)
                                   : std::optional(g.linear_unit_m);
    if (!unit_m || !(*unit_m > 0)) return fail(std::move(out), "unsupported ProjLinearUnits");
    if (!is_code(d.pcs)) return user_defined(std::move(out), g, keys, d, *unit_m);
    LocatedCrs by_code = epsg_projected(std::move(out), *d.pcs, *unit_m);
    // Some writers spell out an EPSG CRS's parameters too: they serve when the code is unknown.
    if (by_code.crs || !keys.has(kProjCoordTrans)) return by_code;
    return user_defined(std::move(by_code), g, keys, d, *unit_m);
}

LocatedCrs locate(LocatedCrs out, const Georef& g, const GeoKeys& keys, const Declared& d) {
    if (d.model == kModelProjected || (!d.model && d.pcs)) return projected(std::move(out), g, keys, d);
    if (d.model == kModelGeographic || (!d.model && d.gcs)) return geographic(std::move(out), g, keys, d);
    return fail(std::move(out), "unsupported GTModelTypeGeoKey " + std::to_string(*d.model));
}

}  // namespace

LocatedCrs locate_crs(const Georef& georef) {
    const GeoKeys keys(georef.tags);
    const Declared d = declared(georef, keys);
    LocatedCrs out;
    out.has_crs = d.model || d.pcs || d.gcs;
    if (!out.has_crs) {
        out.name = "none";
        out.why_not = "the DEM has no CRS (geotransform only)";
        return out;
    }
    out.name = name_of(georef, keys, d);
    // GeographicLib rejects impossible parameters (k0 <= 0, a parallel beyond a pole) by throwing.
    try {
        return locate(std::move(out), georef, keys, d);
    } catch (const std::exception& e) {
        LocatedCrs bad;
        bad.has_crs = true;
        bad.name = name_of(georef, keys, d);
        bad.why_not = std::string("invalid projection parameters (") + e.what() + ")";
        return bad;
    }
}

}  // namespace hillshadow::sun
