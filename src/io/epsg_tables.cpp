#include "io/epsg_tables.hpp"

namespace hillshadow::io {
namespace {

Ellipsoid from_inverse_flattening(double a, double inverse_f) { return {a, 1.0 / inverse_f}; }

Ellipsoid wgs84() { return from_inverse_flattening(6378137.0, 298.257223563); }
Ellipsoid grs80() { return from_inverse_flattening(6378137.0, 298.257222101); }
// Clarke 1866 is defined by its two axes, not by a flattening.
Ellipsoid clarke1866() { return {6378206.4, (6378206.4 - 6356583.8) / 6378206.4}; }
Ellipsoid international1924() { return from_inverse_flattening(6378388.0, 297.0); }
Ellipsoid wgs72() { return from_inverse_flattening(6378135.0, 298.26); }
Ellipsoid airy1830() { return from_inverse_flattening(6377563.396, 299.3249646); }
Ellipsoid krassowsky1940() { return from_inverse_flattening(6378245.0, 298.3); }

bool in_range(int code, int first, int last) { return code >= first && code <= last; }

}  // namespace

std::optional<Ellipsoid> ellipsoid_of_ellipsoid_code(int code) {
    switch (code) {
        case 7030: return wgs84();
        case 7019: return grs80();
        case 7008: return clarke1866();
        case 7022: return international1924();
        case 7043: return wgs72();
        case 7001: return airy1830();
        case 7024: return krassowsky1940();
        case 7035: return Ellipsoid{6371000.0, 0.0};  // the EPSG "Sphere"
        default: return std::nullopt;
    }
}

std::optional<Ellipsoid> ellipsoid_of_geographic_crs(int code) {
    switch (code) {
        case 4326: case 4979: case 4030:  // WGS 84, its 3D form, "unknown datum, WGS 84 ellipsoid"
            return wgs84();
        case 4269: case 4258: case 4617: case 4283: case 4674: case 4171: case 4167:
        case 4612: case 6668: case 4019: case 4490:  // NAD83, ETRS89, GDA94, SIRGAS 2000, ...
            return grs80();
        case 4267: case 4008:  // NAD27
            return clarke1866();
        case 4230: case 4022:  // ED50
            return international1924();
        case 4322: case 4043:  // WGS 72
            return wgs72();
        case 4277: return airy1830();            // OSGB 1936
        case 4284: case 4214: return krassowsky1940();  // Pulkovo 1942, Beijing 1954
        default: return std::nullopt;
    }
}

std::optional<Ellipsoid> ellipsoid_of_projected_crs(int code) {
    if (in_range(code, 32601, 32660) || in_range(code, 32701, 32760) || code == 3857)
        return wgs84();  // WGS 84 / UTM north and south, Pseudo-Mercator
    if (in_range(code, 25801, 25860) || in_range(code, 26901, 26960) ||
        in_range(code, 31965, 31985))
        return grs80();  // ETRS89 / UTM, NAD83 / UTM, SIRGAS 2000 / UTM
    if (in_range(code, 26701, 26760)) return clarke1866();  // NAD27 / UTM
    if (in_range(code, 23001, 23060)) return international1924();  // ED50 / UTM
    if (in_range(code, 32201, 32260) || in_range(code, 32301, 32360)) return wgs72();
    return std::nullopt;
}

std::optional<double> metres_per_linear_unit(int code) {
    switch (code) {
        case 9001: return 1.0;
        case 9002: return 0.3048;
        case 9003: return 1200.0 / 3937.0;
        case 9036: return 1000.0;
        default: return std::nullopt;
    }
}

}  // namespace hillshadow::io
