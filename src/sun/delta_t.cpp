// ΔT = TT - UT from the polynomial expressions of F. Espenak and J. Meeus, "Five Millennium Canon
// of Solar Eclipses: -1999 to +3000", NASA/TP-2006-214141, section 2.6 (published on NASA's
// eclipse web site as "Polynomial Expressions for Delta T"). They fit the historical values of
// Morrison & Stephenson (2004) and observations to 2005, and extrapolate beyond.
#include <chrono>
#include <cmath>
#include <initializer_list>

#include "hillshadow/error.hpp"
#include "hillshadow/sun.hpp"
#include "sun/spa.hpp"

namespace hillshadow {
namespace {

/// c0 + c1 t + c2 t^2 + ... by Horner's rule.
double poly(double t, std::initializer_list<double> c) {
    double sum = 0;
    for (auto it = c.end(); it != c.begin();) sum = sum * t + *--it;
    return sum;
}

/// The long-term parabola of Morrison & Stephenson, used before -500 and after 2150.
double long_term(double y) {
    const double u = (y - 1820.0) / 100.0;
    return -20.0 + 32.0 * u * u;
}

}  // namespace

double delta_t_model_seconds(double y) {
    if (!std::isfinite(y) || y < -1999.0 || y >= 3001.0)
        throw UsageError("no delta T model for the year " + std::to_string(static_cast<long long>(std::floor(y))) +
                         " (the Espenak & Meeus polynomials cover -1999..3000): give delta T explicitly");
    if (y < -500) return long_term(y);
    if (y < 500)
        return poly(y / 100.0, {10583.6, -1014.41, 33.78311, -5.952053, -0.1798452, 0.022174192, 0.0090316521});
    if (y < 1600)
        return poly((y - 1000.0) / 100.0,
                    {1574.2, -556.01, 71.23472, 0.319781, -0.8503463, -0.005050998, 0.0083572073});
    if (y < 1700) return poly(y - 1600.0, {120.0, -0.9808, -0.01532, 1.0 / 7129.0});
    if (y < 1800) return poly(y - 1700.0, {8.83, 0.1603, -0.0059285, 0.00013336, -1.0 / 1174000.0});
    if (y < 1860)
        return poly(y - 1800.0, {13.72, -0.332447, 0.0068612, 0.0041116, -0.00037436, 0.0000121272, -0.0000001699,
                                 0.000000000875});
    if (y < 1900) return poly(y - 1860.0, {7.62, 0.5737, -0.251754, 0.01680668, -0.0004473624, 1.0 / 233174.0});
    if (y < 1920) return poly(y - 1900.0, {-2.79, 1.494119, -0.0598939, 0.0061966, -0.000197});
    if (y < 1941) return poly(y - 1920.0, {21.20, 0.84493, -0.076100, 0.0020936});
    if (y < 1961) return poly(y - 1950.0, {29.07, 0.407, -1.0 / 233.0, 1.0 / 2547.0});
    if (y < 1986) return poly(y - 1975.0, {45.45, 1.067, -1.0 / 260.0, -1.0 / 718.0});
    if (y < 2005)
        return poly(y - 2000.0, {63.86, 0.3345, -0.060374, 0.0017275, 0.000651814, 0.00002373599});
    if (y < 2050) return poly(y - 2000.0, {62.92, 0.32217, 0.005589});
    // 2050..2150 blends the 2005..2050 trend into the long-term parabola without a jump at 2150.
    if (y < 2150) return long_term(y) - 0.5628 * (2150.0 - y);
    return long_term(y);
}

namespace spa {

double decimal_year(double unix_seconds) {
    using namespace std::chrono;
    const auto day = sys_days{days{static_cast<long long>(std::floor(unix_seconds / 86400.0))}};
    const year y = year_month_day{day}.year();
    const auto unix_of = [](year_month_day d) { return 86400.0 * sys_days{d}.time_since_epoch().count(); };
    const double start = unix_of(y / January / 1), end = unix_of((y + years{1}) / January / 1);
    return static_cast<int>(y) + (unix_seconds - start) / (end - start);
}

}  // namespace spa
}  // namespace hillshadow
