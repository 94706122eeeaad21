#include "sun/geokeys.hpp"

#include <algorithm>
#include <cstddef>

namespace hillshadow::sun {
namespace {

constexpr int kInEntry = 0;
constexpr int kDoubleParams = 34736;
constexpr int kAsciiParams = 34737;
constexpr std::size_t kHeaderShorts = 4;
constexpr std::size_t kEntryShorts = 4;

}  // namespace

GeoKeys::GeoKeys(const GeoTiffTags& tags) : tags_(tags) {
    const auto& dir = tags.key_directory;
    if (dir.size() < kHeaderShorts) return;
    // Trust the stored shorts over NumberOfKeys when the two disagree (truncated directories).
    const std::size_t stored = (dir.size() - kHeaderShorts) / kEntryShorts;
    const std::size_t n = std::min<std::size_t>(dir[3], stored);
    for (std::size_t i = 0; i < n; ++i) {
        const std::size_t at = kHeaderShorts + i * kEntryShorts;
        entries_.emplace(int(dir[at]), Entry{int(dir[at + 1]), int(dir[at + 2]), int(dir[at + 3])});
    }
}

std::optional<int> GeoKeys::code(int id) const {
    const auto it = entries_.find(id);
    if (it == entries_.end() || it->second.location != kInEntry) return std::nullopt;
    return it->second.value;
}

std::optional<double> GeoKeys::number(int id) const {
    const auto it = entries_.find(id);
    if (it == entries_.end()) return std::nullopt;
    const Entry& e = it->second;
    if (e.location == kInEntry) return double(e.value);
    if (e.location != kDoubleParams || e.count < 1) return std::nullopt;
    if (std::size_t(e.value) >= tags_.double_params.size()) return std::nullopt;
    return tags_.double_params[std::size_t(e.value)];
}

std::optional<double> GeoKeys::first_number(std::initializer_list<int> ids) const {
    for (int id : ids)
        if (auto v = number(id)) return v;
    return std::nullopt;
}

std::optional<std::string> GeoKeys::text(int id) const {
    const auto it = entries_.find(id);
    if (it == entries_.end() || it->second.location != kAsciiParams) return std::nullopt;
    const Entry& e = it->second;
    const std::string& all = tags_.ascii_params;
    if (std::size_t(e.value) >= all.size()) return std::nullopt;
    std::string value = all.substr(std::size_t(e.value), std::size_t(e.count));
    while (!value.empty() && (value.back() == '|' || value.back() == '\0')) value.pop_back();
    return value;
}

}  // namespace hillshadow::sun
