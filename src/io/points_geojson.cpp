// Query points from GeoJSON (see include/hillshadow/points_io.hpp): a small JSON parser that
// keeps the line of every value (for messages), and the Point features read from its tree.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <utility>

#include "hillshadow/error.hpp"
#include "hillshadow/points_io.hpp"
#include "io/points_reader.hpp"

namespace hillshadow {

namespace {

constexpr int kMaxDepth = 64;

struct JsonValue {
    enum class Type { Null, Bool, Number, String, Array, Object } type = Type::Null;
    int line = 0;
    bool boolean = false;
    double number = 0;
    std::string text;  ///< a string, or a number's spelling
    std::vector<JsonValue> items;
    std::vector<std::pair<std::string, JsonValue>> members;

    /// The member named key (case-insensitively), or nullptr.
    const JsonValue* member(const std::string& key, bool ignore_case = false) const {
        for (const auto& m : members)
            if (ignore_case ? io::lower(m.first) == key : m.first == key) return &m.second;
        return nullptr;
    }
};

class JsonParser {
public:
    JsonParser(const std::string& text, const std::string& name) : s_(text), name_(name) {}

    JsonValue document() {
        JsonValue v = value(0);
        skip_blanks();
        if (pos_ != s_.size()) fail("unexpected text after the JSON document");
        return v;
    }

private:
    [[noreturn]] void fail(const std::string& why) const {
        throw Error(name_ + ":" + std::to_string(line_) + ": " + why);
    }
    void skip_blanks() {
        while (pos_ < s_.size() && (s_[pos_] == ' ' || s_[pos_] == '\t' || s_[pos_] == '\r' || s_[pos_] == '\n')) {
            if (s_[pos_] == '\n') ++line_;
            ++pos_;
        }
    }
    char peek() {
        skip_blanks();
        if (pos_ >= s_.size()) fail("unexpected end of the JSON document");
        return s_[pos_];
    }
    void expect(char c) {
        if (peek() != c) fail(std::string("expected '") + c + "'");
        ++pos_;
    }
    bool literal(const char* word) {
        const std::string w(word);
        if (s_.compare(pos_, w.size(), w) != 0) return false;
        pos_ += w.size();
        return true;
    }

    JsonValue value(int depth) {
        if (depth > kMaxDepth) fail("JSON nested too deeply");
        const char c = peek();
        JsonValue v;
        v.line = line_;
        if (c == '{') return object(depth, v);
        if (c == '[') return array(depth, v);
        if (c == '"') {
            v.type = JsonValue::Type::String;
            v.text = string();
        } else if (literal("true") || literal("false")) {
            v.type = JsonValue::Type::Bool;
            v.boolean = s_[pos_ - 1] == 'e' && s_[pos_ - 2] == 'u';
        } else if (literal("null")) {
            v.type = JsonValue::Type::Null;
        } else {
            number(v);
        }
        return v;
    }

    JsonValue& object(int depth, JsonValue& v) {
        v.type = JsonValue::Type::Object;
        ++pos_;
        if (peek() == '}') return ++pos_, v;
        for (;;) {
            if (peek() != '"') fail("expected a member name in quotes");
            std::string key = string();
            expect(':');
            v.members.emplace_back(std::move(key), value(depth + 1));
            if (peek() == '}') return ++pos_, v;
            expect(',');
        }
    }

    JsonValue& array(int depth, JsonValue& v) {
        v.type = JsonValue::Type::Array;
        ++pos_;
        if (peek() == ']') return ++pos_, v;
        for (;;) {
            v.items.push_back(value(depth + 1));
            if (peek() == ']') return ++pos_, v;
            expect(',');
        }
    }

    void number(JsonValue& v) {
        const std::size_t start = pos_;
        while (pos_ < s_.size() && std::string("+-0123456789.eE").find(s_[pos_]) != std::string::npos) ++pos_;
        v.text = s_.substr(start, pos_ - start);
        const std::optional<double> n = v.text.empty() ? std::nullopt : io::parse_number(v.text);
        if (!n) fail(v.text.empty() ? "unexpected character in JSON" : "bad number '" + v.text + "'");
        v.type = JsonValue::Type::Number;
        v.number = *n;
    }

    unsigned hex4() {
        if (pos_ + 4 > s_.size()) fail("bad \\u escape");
        unsigned u = 0;
        for (int k = 0; k < 4; ++k) {
            const char c = s_[pos_++];
            u <<= 4;
            if (c >= '0' && c <= '9') u |= unsigned(c - '0');
            else if (c >= 'a' && c <= 'f') u |= unsigned(c - 'a' + 10);
            else if (c >= 'A' && c <= 'F') u |= unsigned(c - 'A' + 10);
            else fail("bad \\u escape");
        }
        return u;
    }

    static void utf8(std::string& out, unsigned cp) {
        if (cp < 0x80) {
            out += char(cp);
        } else if (cp < 0x800) {
            out += char(0xC0 | (cp >> 6));
            out += char(0x80 | (cp & 0x3F));
        } else if (cp < 0x10000) {
            out += char(0xE0 | (cp >> 12));
            out += char(0x80 | ((cp >> 6) & 0x3F));
            out += char(0x80 | (cp & 0x3F));
        } else {
            out += char(0xF0 | (cp >> 18));
            out += char(0x80 | ((cp >> 12) & 0x3F));
            out += char(0x80 | ((cp >> 6) & 0x3F));
            out += char(0x80 | (cp & 0x3F));
        }
    }

    void escape(std::string& out) {
        if (pos_ >= s_.size()) fail("unterminated string");
        const char c = s_[pos_++];
        switch (c) {
            case '"': case '\\': case '/': out += c; return;
            case 'b': out += '\b'; return;
            case 'f': out += '\f'; return;
            case 'n': out += '\n'; return;
            case 'r': out += '\r'; return;
            case 't': out += '\t'; return;
            case 'u': break;
            default: fail(std::string("bad escape '\\") + c + "'");
        }
        unsigned cp = hex4();
        if (cp >= 0xD800 && cp < 0xDC00 && s_.compare(pos_, 2, "\\u") == 0) {
            pos_ += 2;
            const unsigned low = hex4();
            if (low < 0xDC00 || low >= 0xE000) fail("bad \\u surrogate pair");
            cp = 0x10000 + ((cp - 0xD800) << 10) + (low - 0xDC00);
        }
        utf8(out, cp);
    }

    std::string string() {
        ++pos_;  // the opening quote
        std::string out;
        for (;;) {
            if (pos_ >= s_.size()) fail("unterminated string");
            const char c = s_[pos_++];
            if (c == '"') return out;
            if (c == '\\') escape(out);
            else if (static_cast<unsigned char>(c) < 0x20) fail("control character in a string");
            else out += c;
        }
    }

    const std::string& s_;
    const std::string& name_;
    std::size_t pos_ = 0;
    int line_ = 1;
};

[[noreturn]] void fail_at(const std::string& name, const JsonValue& v, const std::string& why) {
    throw Error(name + ":" + std::to_string(v.line) + ": " + why);
}

std::string id_text(const JsonValue& v) {
    if (v.type == JsonValue::Type::String) return v.text;
    if (v.type == JsonValue::Type::Number) return v.text;
    return "";
}

/// A legacy "crs" member naming anything but OGC CRS84 / EPSG:4326: x,y in the DEM's CRS.
PointCoordinates coordinates_of(const JsonValue& root) {
    const JsonValue* crs = root.member("crs");
    if (!crs || crs->type != JsonValue::Type::Object) return PointCoordinates::LonLat;
    const JsonValue* props = crs->member("properties");
    const JsonValue* name = props ? props->member("name") : nullptr;
    if (!name || name->type != JsonValue::Type::String) return PointCoordinates::LonLat;
    const std::string n = io::lower(name->text);
    const bool lonlat = n.find("crs84") != std::string::npos || n == "epsg:4326" ||
                        n.find("epsg::4326") != std::string::npos;
    return lonlat ? PointCoordinates::LonLat : PointCoordinates::Crs;
}

PointRecord feature_point(const JsonValue& f, std::size_t index, PointCoordinates coordinates,
                          const std::string& name) {
    if (f.type != JsonValue::Type::Object) fail_at(name, f, "a feature must be an object");
    const JsonValue* geometry = f.member("geometry");
    if (!geometry || geometry->type != JsonValue::Type::Object) fail_at(name, f, "feature without a geometry");
    const JsonValue* type = geometry->member("type");
    if (!type || type->type != JsonValue::Type::String || type->text != "Point")
        fail_at(name, *geometry, "geometry is not a Point (" + (type ? type->text : std::string("no type")) + ")");
    const JsonValue* c = geometry->member("coordinates");
    if (!c || c->type != JsonValue::Type::Array || c->items.size() < 2)
        fail_at(name, *geometry, "a Point needs coordinates [x, y]");
    for (std::size_t k = 0; k < 2; ++k)
        if (c->items[k].type != JsonValue::Type::Number) fail_at(name, c->items[k], "a coordinate is not a number");
    PointRecord r;
    r.line = f.line;
    r.a = c->items[0].number;
    r.b = c->items[1].number;
    const JsonValue* props = f.member("properties");
    if (props && props->type != JsonValue::Type::Object) props = nullptr;
    if (const JsonValue* id = f.member("id")) r.id = id_text(*id);
    if (r.id.empty() && props)
        if (const JsonValue* id = props->member("id", true)) r.id = id_text(*id);
    if (r.id.empty()) r.id = std::to_string(index + 1);
    if (const JsonValue* h = props ? props->member("height_above_ground", true) : nullptr) {
        if (h->type == JsonValue::Type::Number) r.height_above_ground = h->number;
        else if (h->type != JsonValue::Type::Null) fail_at(name, *h, "height_above_ground is not a number");
        r.line = h->line;
    }
    io::check_record(r, coordinates, name);
    r.line = f.line;
    return r;
}

}  // namespace

PointFile parse_points_geojson(const std::string& text, const std::string& name) {
    const JsonValue root = JsonParser(text, name).document();
    if (root.type != JsonValue::Type::Object) fail_at(name, root, "expected a GeoJSON FeatureCollection");
    const JsonValue* type = root.member("type");
    const std::string t = type && type->type == JsonValue::Type::String ? type->text : "";
    PointFile out;
    out.coordinates = coordinates_of(root);
    if (t == "Feature") {
        out.points.push_back(feature_point(root, 0, out.coordinates, name));
        return out;
    }
    if (t != "FeatureCollection") fail_at(name, root, "expected a GeoJSON FeatureCollection or Feature");
    const JsonValue* features = root.member("features");
    if (!features || features->type != JsonValue::Type::Array)
        fail_at(name, root, "a FeatureCollection needs a \"features\" array");
    for (const JsonValue& f : features->items) out.points.push_back(feature_point(f, out.points.size(), out.coordinates, name));
    return out;
}

}  // namespace hillshadow
