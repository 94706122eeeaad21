// A minimal JSON object writer for --json outputs (flat objects, numbers, strings, arrays of
// numbers, null): enough for `info` and `sun`, without a dependency.
#pragma once

#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

namespace hillshadow::cli {

class JsonObject {
public:
    JsonObject& number(const std::string& key, std::optional<double> value, int digits = 10) {
        return raw(key, value && std::isfinite(*value) ? format(*value, digits) : "null");
    }
    JsonObject& integer(const std::string& key, std::optional<long long> value) {
        return raw(key, value ? std::to_string(*value) : "null");
    }
    JsonObject& string(const std::string& key, const std::optional<std::string>& value) {
        return raw(key, value ? quote(*value) : "null");
    }
    JsonObject& numbers(const std::string& key, const std::vector<double>& values, int digits = 15) {
        std::string s = "[";
        for (std::size_t i = 0; i < values.size(); ++i) s += (i ? ", " : "") + format(values[i], digits);
        return raw(key, s + "]");
    }
    std::string str() const { return "{" + body_ + "}"; }

private:
    JsonObject& raw(const std::string& key, const std::string& value) {
        body_ += (body_.empty() ? "" : ", ") + quote(key) + ": " + value;
        return *this;
    }
    static std::string format(double v, int digits) {
        char buf[64];
        std::snprintf(buf, sizeof buf, "%.*g", digits, v);
        return buf;
    }
    static std::string quote(const std::string& s) {
        std::string out = "\"";
        for (char c : s) {
            if (c == '"' || c == '\\') out += '\\';
            if (static_cast<unsigned char>(c) < 0x20) {
                char buf[8];
                std::snprintf(buf, sizeof buf, "\\u%04x", c);
                out += buf;
                continue;
            }
            out += c;
        }
        return out + "\"";
    }
    std::string body_;
};

}  // namespace hillshadow::cli
