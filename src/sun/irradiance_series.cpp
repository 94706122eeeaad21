// A measured series of GHI, DNI and DHI (include/hillshadow/diffuse.hpp): read from a CSV,
// linearly interpolated, with the gaps and bad rows of a --dni series (irradiance.hpp).
#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <sstream>

#include "hillshadow/diffuse.hpp"
#include "hillshadow/error.hpp"
#include "hillshadow/time.hpp"
#include "sun/measured_series.hpp"

namespace hillshadow {

namespace {

std::vector<std::string> fields(const std::string& line) {
    std::vector<std::string> out;
    std::stringstream ss(line);
    for (std::string f; std::getline(ss, f, ',');) out.push_back(sun::trim_field(f));
    if (!line.empty() && line.back() == ',') out.push_back("");
    return out;
}

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return s;
}

/// Where each column the series needs sits in a row (-1: absent).
struct Columns {
    int time = -1, ghi = -1, dni = -1, dhi = -1;
    std::size_t needed = 0;  ///< fields a row must have: one past the last column used
};

Columns header_columns(const std::vector<std::string>& header, const std::string& where) {
    Columns c;
    for (std::size_t k = 0; k < header.size(); ++k) {
        const std::string name = lower(header[k]);
        int* slot = name == "time" ? &c.time : name == "ghi" ? &c.ghi : name == "dni" ? &c.dni : name == "dhi" ? &c.dhi : nullptr;
        if (!slot) continue;
        if (*slot >= 0) throw Error(where + "the column '" + name + "' is named twice");
        *slot = int(k);
        c.needed = std::max(c.needed, k + 1);
    }
    const int given = int(c.ghi >= 0) + int(c.dni >= 0) + int(c.dhi >= 0);
    if (c.time < 0 || given < 2)
        throw Error(where + "expected a header naming time and two or three of ghi, dni, dhi");
    return c;
}

double irradiance_value(const std::string& text, const char* name, const std::string& where) {
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(v) || v < 0)
        throw Error(where + "bad " + name + " '" + text + "' (expected a number >= 0, W/m2)");
    return v;
}

double mix(double a, double b, double f) { return a + f * (b - a); }

}  // namespace

PartialIrradiance IrradianceSeries::at(double t) const {
    const std::size_t i = sun::series_index(unix_seconds, t, name, "irradiance");
    if (unix_seconds[i] == t) return rows[i];
    const double t0 = unix_seconds[i - 1], t1 = unix_seconds[i];
    if (t1 - t0 > max_gap_seconds)
        throw Error(name + ": a gap in the irradiance series from " + sun::series_time(t0) + " (line " + std::to_string(lines[i - 1]) +
                    ") to " + sun::series_time(t1) + " (line " + std::to_string(lines[i]) + ") around " + sun::series_time(t));
    const double f = (t - t0) / (t1 - t0);
    PartialIrradiance p = rows[i];
    p.ghi = mix(rows[i - 1].ghi, rows[i].ghi, f);
    p.dni = mix(rows[i - 1].dni, rows[i].dni, f);
    p.dhi = mix(rows[i - 1].dhi, rows[i].dhi, f);
    return p;
}

IrradianceSeries read_irradiance_csv(const std::string& path, const std::string& tz) {
    std::ifstream in(path);
    if (!in) throw Error(path + ": cannot read the irradiance series");
    IrradianceSeries s;
    s.name = path;
    Columns columns;
    bool header = false;
    std::string line;
    for (int number = 1; std::getline(in, line); ++number) {
        const std::string text = sun::trim_field(line);
        if (text.empty() || text[0] == '#') continue;
        const std::string where = path + ":" + std::to_string(number) + ": ";
        const std::vector<std::string> f = fields(text);
        if (!header) {
            columns = header_columns(f, where);
            header = true;
            continue;
        }
        if (f.size() < columns.needed)
            throw Error(where + "expected " + std::to_string(columns.needed) + " fields, found " + std::to_string(f.size()));
        double t = 0;
        try {
            t = parse_time(f[std::size_t(columns.time)], tz).unix_seconds;
        } catch (const Error& e) {
            throw Error(where + "bad time '" + f[std::size_t(columns.time)] + "': " + e.what());
        }
        PartialIrradiance p;
        if ((p.has_ghi = columns.ghi >= 0)) p.ghi = irradiance_value(f[std::size_t(columns.ghi)], "ghi", where);
        if ((p.has_dni = columns.dni >= 0)) p.dni = irradiance_value(f[std::size_t(columns.dni)], "dni", where);
        if ((p.has_dhi = columns.dhi >= 0)) p.dhi = irradiance_value(f[std::size_t(columns.dhi)], "dhi", where);
        if (!s.unix_seconds.empty() && !(t > s.unix_seconds.back()))
            throw Error(where + "the times must increase from row to row");
        s.unix_seconds.push_back(t);
        s.rows.push_back(p);
        s.lines.push_back(number);
    }
    if (!header) throw Error(path + ": no header (time and two or three of ghi, dni, dhi)");
    if (s.unix_seconds.empty()) throw Error(path + ": no irradiance rows");
    return s;
}

}  // namespace hillshadow
