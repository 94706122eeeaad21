#include "io/channel_choice.hpp"

#include <algorithm>
#include <cctype>

#include "hillshadow/error.hpp"

namespace hillshadow::io {
namespace {

bool has_channel_names(const std::string& format) { return format == "openexr"; }

std::string name_of(const Channels& channels, int index) {
    return index < int(channels.names.size()) ? channels.names[index] : std::to_string(index + 1);
}

std::string channel_list(const Channels& channels) {
    std::string list;
    for (int i = 0; i < channels.count; ++i) list += (i ? ", " : "") + name_of(channels, i);
    return list;
}

bool is_number(const std::string& text) {
    return !text.empty() && text.size() < 10 &&
           std::all_of(text.begin(), text.end(), [](unsigned char c) { return std::isdigit(c); });
}

ChannelChoice label(const Channels& channels, const std::string& format, int index) {
    return {index, has_channel_names(format) ? name_of(channels, index) : std::to_string(index + 1)};
}

[[noreturn]] void throw_unknown(const Channels& channels, const std::string& format,
                                const std::string& band, const std::string& path) {
    if (has_channel_names(format))
        throw Error(path + ": no channel '" + band + "' (available: " + channel_list(channels) +
                    ", or a number from 1 to " + std::to_string(channels.count) + ")");
    throw Error(path + ": no band '" + band + "' (available: 1 to " + std::to_string(channels.count) + ")");
}

}  // namespace

ChannelChoice choose_channel(const Channels& channels, const std::string& format,
                             const std::string& band, const std::string& path) {
    if (band.empty()) {
        if (channels.count == 1) return label(channels, format, 0);
        if (has_channel_names(format))
            throw Error(path + ": has " + std::to_string(channels.count) + " channels (" +
                        channel_list(channels) + "); choose one with --band NAME");
        throw Error(path + ": has " + std::to_string(channels.count) +
                    " bands; choose one with --band N");
    }
    if (is_number(band)) {
        const int number = std::stoi(band);
        if (number >= 1 && number <= channels.count) return label(channels, format, number - 1);
    } else if (has_channel_names(format)) {
        for (int i = 0; i < channels.count; ++i)
            if (name_of(channels, i) == band) return label(channels, format, i);
    }
    throw_unknown(channels, format, band, path);
}

}  // namespace hillshadow::io
