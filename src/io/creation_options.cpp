#include "io/creation_options.hpp"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <functional>
#include <map>
#include <optional>

#include "hillshadow/error.hpp"

namespace hillshadow::io {
namespace {

std::string upper(std::string text) {
    std::transform(text.begin(), text.end(), text.begin(),
                   [](unsigned char c) { return char(std::toupper(c)); });
    return text;
}

struct Option {
    std::string text;   // as the user wrote it, for messages
    std::string key;    // upper case
    std::string value;  // upper case
};

[[noreturn]] void bad_value(const Option& option, const std::string& expected) {
    throw UsageError("-co " + option.text + ": unknown value (expected " + expected + ")");
}

Option split(const std::string& text) {
    const auto eq = text.find('=');
    if (eq == std::string::npos || eq == 0)
        throw UsageError("-co " + text + ": expected KEY=VALUE");
    return {text, upper(text.substr(0, eq)), upper(text.substr(eq + 1))};
}

std::optional<int> to_int(const std::string& text) {
    if (text.empty() || text.size() > 9 ||
        !std::all_of(text.begin(), text.end(), [](unsigned char c) { return std::isdigit(c); }))
        return std::nullopt;
    return std::atoi(text.c_str());
}

int int_in_range(const Option& option, int low, int high) {
    const auto value = to_int(option.value);
    if (!value || *value < low || *value > high)
        throw UsageError("-co " + option.text + ": expected an integer from " + std::to_string(low) +
                         " to " + std::to_string(high));
    return *value;
}

bool yes_no(const Option& option) {
    const std::string& v = option.value;
    if (v == "YES" || v == "TRUE" || v == "ON" || v == "1") return true;
    if (v == "NO" || v == "FALSE" || v == "OFF" || v == "0") return false;
    bad_value(option, "YES, NO");
}

Compression compression_of(const Option& option) {
    static const std::map<std::string, Compression> names = {
        {"NONE", Compression::None}, {"LZW", Compression::Lzw},
        {"DEFLATE", Compression::Deflate}, {"PACKBITS", Compression::PackBits}};
    const auto it = names.find(option.value);
    if (it == names.end()) bad_value(option, "NONE, LZW, DEFLATE, PACKBITS");
    return it->second;
}

BigTiffMode bigtiff_of(const Option& option) {
    static const std::map<std::string, BigTiffMode> names = {
        {"YES", BigTiffMode::Yes}, {"NO", BigTiffMode::No},
        {"IF_NEEDED", BigTiffMode::IfNeeded}, {"IF_SAFER", BigTiffMode::IfSafer}};
    const auto it = names.find(option.value);
    if (it == names.end()) bad_value(option, "YES, NO, IF_NEEDED, IF_SAFER");
    return it->second;
}

struct BlockSizes {
    std::optional<Option> x, y;
};

void apply(const Option& option, GTiffOptions& out, BlockSizes& blocks) {
    using Setter = std::function<void(const Option&)>;
    static const char* const kKeys = "COMPRESS, ZLEVEL, PREDICTOR, TILED, BLOCKXSIZE, BLOCKYSIZE, BIGTIFF";
    const std::map<std::string, Setter> setters = {
        {"COMPRESS", [&](const Option& o) { out.compression = compression_of(o); }},
        {"ZLEVEL", [&](const Option& o) { out.zlevel = int_in_range(o, 1, 9); }},
        {"PREDICTOR", [&](const Option& o) {
             out.predictor = int_in_range(o, 1, 3);
             out.predictor_option = o.text;
         }},
        {"TILED", [&](const Option& o) { out.tiled = yes_no(o); }},
        {"BLOCKXSIZE", [&](const Option& o) { blocks.x = o; }},
        {"BLOCKYSIZE", [&](const Option& o) { blocks.y = o; }},
        {"BIGTIFF", [&](const Option& o) { out.bigtiff = bigtiff_of(o); }},
    };
    const auto it = setters.find(option.key);
    if (it == setters.end())
        throw UsageError("-co " + option.text + ": unknown creation option (expected " + kKeys + ")");
    it->second(option);
}

// Tiles must be multiples of 16 (TIFF 6.0) and are buffered whole while writing, hence the
// 4096 cap (64 MB for a Float32 tile); strips only take a row count.
void apply_block_sizes(const BlockSizes& blocks, GTiffOptions& out) {
    constexpr int kMax = 4096;
    if (out.tiled) {
        for (const auto* option : {&blocks.x, &blocks.y}) {
            if (!*option) continue;
            const int size = int_in_range(**option, 16, kMax);
            if (size % 16 != 0)
                throw UsageError("-co " + (*option)->text + ": tile sizes must be multiples of 16");
            (option == &blocks.x ? out.block_x : out.block_y) = size;
        }
        return;
    }
    if (blocks.x) int_in_range(*blocks.x, 1, 1 << 30);  // checked, but strips span whole rows
    if (blocks.y) {
        out.block_y = int_in_range(*blocks.y, 1, 1 << 30);
        out.rows_per_strip_set = true;
    }
}

}  // namespace

GTiffOptions parse_gtiff_options(const std::vector<std::string>& options) {
    GTiffOptions out;
    BlockSizes blocks;
    for (const auto& text : options) apply(split(text), out, blocks);
    apply_block_sizes(blocks, out);
    return out;
}

}  // namespace hillshadow::io
