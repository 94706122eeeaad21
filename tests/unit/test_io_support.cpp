#include "unit/test_io_support.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include <sys/wait.h>

#include <gtest/gtest.h>

namespace hillshadow::test {
namespace {

namespace fs = std::filesystem;

class JsonReader {
public:
    explicit JsonReader(const std::string& text) : s_(text) {}

    Json document() {
        Json value = parse_value();
        skip_space();
        if (pos_ != s_.size()) fail("trailing text");
        return value;
    }

private:
    [[noreturn]] void fail(const char* what) const {
        throw std::runtime_error(std::string("JSON: ") + what + " at offset " + std::to_string(pos_));
    }
    void skip_space() {
        while (pos_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[pos_]))) ++pos_;
    }
    bool consume(char c) {
        skip_space();
        if (pos_ < s_.size() && s_[pos_] == c) return ++pos_, true;
        return false;
    }
    void expect(char c) {
        if (!consume(c)) fail("unexpected character");
    }
    bool consume_word(const char* word) {
        const std::string w(word);
        if (s_.compare(pos_, w.size(), w) != 0) return false;
        pos_ += w.size();
        return true;
    }

    Json parse_value() {
        skip_space();
        if (pos_ >= s_.size()) fail("unexpected end");
        const char c = s_[pos_];
        Json v;
        if (c == '{') return parse_object();
        if (c == '[') return parse_array();
        if (c == '"') return v.kind = Json::Kind::String, v.string = parse_string(), v;
        if (consume_word("true")) return v.kind = Json::Kind::Bool, v.boolean = true, v;
        if (consume_word("false")) return v.kind = Json::Kind::Bool, v;
        if (consume_word("null")) return v;
        return parse_number();
    }
    Json parse_number() {
        const char* begin = s_.c_str() + pos_;
        char* end = nullptr;
        Json v;
        v.kind = Json::Kind::Number;
        v.number = std::strtod(begin, &end);
        if (end == begin) fail("bad value");
        pos_ += std::size_t(end - begin);
        return v;
    }
    std::string parse_string() {
        expect('"');
        std::string out;
        while (pos_ < s_.size() && s_[pos_] != '"') {
            char c = s_[pos_++];
            if (c != '\\') {
                out += c;
                continue;
            }
            if (pos_ >= s_.size()) fail("bad escape");
            c = s_[pos_++];
            switch (c) {
                case 'n': out += '\n'; break;
                case 't': out += '\t'; break;
                case 'r': out += '\r'; break;
                case 'b': out += '\b'; break;
                case 'f': out += '\f'; break;
                case 'u': out += '?'; pos_ += 4; break;  // not needed by these tests
                default: out += c;
            }
        }
        if (pos_ >= s_.size()) fail("unterminated string");
        ++pos_;
        return out;
    }
    Json parse_array() {
        expect('[');
        Json v;
        v.kind = Json::Kind::Array;
        if (consume(']')) return v;
        do v.array.push_back(parse_value());
        while (consume(','));
        expect(']');
        return v;
    }
    Json parse_object() {
        expect('{');
        Json v;
        v.kind = Json::Kind::Object;
        if (consume('}')) return v;
        do {
            skip_space();
            std::string key = parse_string();
            expect(':');
            v.object[key] = parse_value();
        } while (consume(','));
        expect('}');
        return v;
    }

    const std::string& s_;
    std::size_t pos_ = 0;
};

const Json& null_json() {
    static const Json null;
    return null;
}

}  // namespace

const Json& Json::operator[](const std::string& key) const {
    if (kind != Kind::Object) return null_json();
    const auto it = object.find(key);
    return it == object.end() ? null_json() : it->second;
}

const Json& Json::operator[](std::size_t index) const {
    return kind == Kind::Array && index < array.size() ? array[index] : null_json();
}

Json parse_json(const std::string& text) { return JsonReader(text).document(); }

std::string shared_dem_dir() {
    const std::string dir = HILLSHADOW_SHARED_DEM_DIR;
    return fs::is_directory(dir) ? dir : "";
}

std::vector<std::string> shared_tifs() {
    std::vector<std::string> tifs;
    const std::string dir = shared_dem_dir();
    if (dir.empty()) return tifs;
    for (const auto& entry : fs::directory_iterator(dir))
        if (entry.path().extension() == ".tif") tifs.push_back(entry.path().string());
    std::sort(tifs.begin(), tifs.end());
    return tifs;
}

std::string scratch_dir(const std::string& name) {
    const fs::path dir = fs::path(HILLSHADOW_TEST_TMP) / "io" / name;
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir.string();
}

std::string scratch_dir_for_this_test() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    return scratch_dir(std::string(info->test_suite_name()) + "." + info->name());
}

bool have_program(const std::string& name) {
    return run("command -v " + name + " >/dev/null 2>&1").has_value();
}

Json gdalinfo(const std::string& path) {
    const auto out = run("gdalinfo -json " + quoted(path) + " 2>/dev/null");
    if (!out) throw std::runtime_error("gdalinfo failed on " + path);
    return parse_json(*out);
}

bool gdal_translate(const std::string& args, const std::string& from, const std::string& to) {
    return run("gdal_translate -q " + args + " " + quoted(from) + " " + quoted(to) + " >/dev/null 2>&1")
        .has_value();
}

std::vector<std::string> files_in(const std::string& dir) {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(dir)) names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

}  // namespace hillshadow::test
