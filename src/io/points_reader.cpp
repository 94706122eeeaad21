// Query points from a CSV file (see include/hillshadow/points_io.hpp), and the choice between
// CSV and GeoJSON.
#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>

#include "hillshadow/error.hpp"
#include "hillshadow/points_io.hpp"
#include "io/points_reader.hpp"

namespace hillshadow {

namespace io {

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return s;
}

std::optional<double> parse_number(const std::string& text) {
    std::size_t b = 0, e = text.size();
    while (b < e && std::isspace(static_cast<unsigned char>(text[b]))) ++b;
    while (e > b && std::isspace(static_cast<unsigned char>(text[e - 1]))) --e;
    if (b == e) return std::nullopt;
    const std::string t = text.substr(b, e - b);
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(t.c_str(), &end);
    if (end != t.c_str() + t.size() || errno == ERANGE || !std::isfinite(v)) return std::nullopt;
    return v;
}

void check_record(const PointRecord& r, PointCoordinates coordinates, const std::string& name) {
    const auto fail = [&](const std::string& why) {
        throw Error(name + ":" + std::to_string(r.line) + ": " + why);
    };
    if (coordinates == PointCoordinates::LonLat && !(std::abs(r.b) <= 90.0))
        fail("latitude " + std::to_string(r.b) + " is beyond +-90 degrees");
    if (r.height_above_ground && !(*r.height_above_ground >= 0.0))
        fail("height_above_ground must be a number >= 0");
}

}  // namespace io

namespace {

/// Splits one CSV line into fields (double quotes, "" inside them). nullopt: an unclosed quote.
std::optional<std::vector<std::string>> split_csv(const std::string& line) {
    std::vector<std::string> fields(1);
    bool quoted = false;
    for (std::size_t i = 0; i < line.size(); ++i) {
        const char c = line[i];
        if (quoted) {
            if (c != '"') fields.back() += c;
            else if (i + 1 < line.size() && line[i + 1] == '"') fields.back() += '"', ++i;
            else quoted = false;
        } else if (c == '"') {
            quoted = true;
        } else if (c == ',') {
            fields.emplace_back();
        } else {
            fields.back() += c;
        }
    }
    if (quoted) return std::nullopt;
    return fields;
}

std::string trimmed(const std::string& s) {
    std::size_t b = 0, e = s.size();
    while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
    while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
    return s.substr(b, e - b);
}

bool blank(const std::string& s) { return trimmed(s).empty(); }

/// Where each recognised column is (-1: absent).
struct CsvColumns {
    int a = -1, b = -1, id = -1, height = -1;
    PointCoordinates coordinates = PointCoordinates::Crs;
    std::string a_name, b_name;
};

CsvColumns header_columns(const std::vector<std::string>& header, const std::string& where) {
    std::map<std::string, int> at;
    for (std::size_t i = 0; i < header.size(); ++i) {
        const std::string key = io::lower(trimmed(header[i]));
        if (key.empty()) continue;
        if (at.count(key)) throw Error(where + ": column '" + key + "' appears twice");
        at[key] = int(i);
    }
    const auto col = [&](const char* k) { return at.count(k) ? at[k] : -1; };
    const bool xy = col("x") >= 0 || col("y") >= 0, lonlat = col("lon") >= 0 || col("lat") >= 0;
    if (xy && lonlat) throw Error(where + ": give either x,y or lon,lat columns, not both");
    if (!xy && !lonlat) throw Error(where + ": no coordinate columns (expected x,y or lon,lat)");
    CsvColumns c;
    c.coordinates = xy ? PointCoordinates::Crs : PointCoordinates::LonLat;
    c.a_name = xy ? "x" : "lon";
    c.b_name = xy ? "y" : "lat";
    c.a = col(c.a_name.c_str());
    c.b = col(c.b_name.c_str());
    if (c.a < 0 || c.b < 0)
        throw Error(where + ": column '" + (c.a < 0 ? c.a_name : c.b_name) + "' is missing");
    c.id = col("id");
    c.height = col("height_above_ground");
    return c;
}

PointRecord csv_record(const std::vector<std::string>& f, const CsvColumns& c, int line, std::size_t index,
                       const std::string& name) {
    const std::string where = name + ":" + std::to_string(line);
    const auto field = [&](int i) { return i >= 0 && std::size_t(i) < f.size() ? f[std::size_t(i)] : std::string(); };
    const auto coordinate = [&](int i, const std::string& column) {
        const std::string text = trimmed(field(i));
        if (text.empty()) throw Error(where + ": missing " + column);
        const std::optional<double> v = io::parse_number(text);
        if (!v) throw Error(where + ": " + column + " '" + text + "' is not a number");
        return *v;
    };
    PointRecord r;
    r.line = line;
    r.a = coordinate(c.a, c.a_name);
    r.b = coordinate(c.b, c.b_name);
    r.id = trimmed(field(c.id));
    if (r.id.empty()) r.id = std::to_string(index + 1);
    const std::string h = trimmed(field(c.height));
    if (!h.empty()) {
        r.height_above_ground = io::parse_number(h);
        if (!r.height_above_ground) throw Error(where + ": height_above_ground '" + h + "' is not a number");
    }
    io::check_record(r, c.coordinates, name);
    return r;
}

bool ends_with_ci(const std::string& s, const std::string& suffix) {
    return s.size() >= suffix.size() && io::lower(s.substr(s.size() - suffix.size())) == suffix;
}

}  // namespace

PointFile read_points_csv(std::istream& in, const std::string& name) {
    PointFile out;
    std::optional<CsvColumns> columns;
    std::string line;
    for (int number = 1; std::getline(in, line); ++number) {
        if (number == 1 && line.compare(0, 3, "\xEF\xBB\xBF") == 0) line.erase(0, 3);
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (blank(line)) continue;
        const std::string where = name + ":" + std::to_string(number);
        if (line.find('\0') != std::string::npos) throw Error(where + ": not a text file");
        const auto fields = split_csv(line);
        if (!fields) throw Error(where + ": unclosed quote");
        if (!columns) {
            columns = header_columns(*fields, where);
            out.coordinates = columns->coordinates;
            continue;
        }
        out.points.push_back(csv_record(*fields, *columns, number, out.points.size(), name));
    }
    if (in.bad()) throw Error(name + ": read error");
    if (!columns) throw Error(name + ": empty file (expected a header row: id,x,y or id,lon,lat)");
    return out;
}

PointFile read_points(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error(path + ": cannot open: " + std::strerror(errno));
    std::ostringstream text;
    text << in.rdbuf();
    if (in.bad()) throw Error(path + ": read error");
    const std::string s = text.str();
    const std::size_t first = s.find_first_not_of(" \t\r\n");
    const bool json = ends_with_ci(path, ".geojson") || ends_with_ci(path, ".json") ||
                      (first != std::string::npos && s[first] == '{');
    if (json) return parse_points_geojson(s, path);
    std::istringstream lines(s);
    return read_points_csv(lines, path);
}

}  // namespace hillshadow
