#include "io/channel_choice.hpp"

#include <algorithm>
#include <cctype>

#include "hillshadow/error.hpp"

namespace hillshadow::io {
namespace {

bool has_channel_names(const std::string& format) { return format == "openexr"; }

std::string name_of(const OIIO::ImageSpec& spec, int index) {
    return index < int(spec.channelnames.size()) ? spec.channelnames[index] : std::to_string(index + 1);
}

std::string channel_list(const OIIO::ImageSpec& spec) {
    std::string list;
    for (int i = 0; i < spec.nchannels; ++i) list += (i ? ", " : "") + name_of(spec, i);
    return list;
}

bool is_number(const std::string& text) {
    return !text.empty() && text.size() < 10 &&
           std::all_of(text.begin(), text.end(), [](unsigned char c) { return std::isdigit(c); });
}

ChannelChoice label(const OIIO::ImageSpec& spec, const std::string& format, int index) {
    return {index, has_channel_names(format) ? name_of(spec, index) : std::to_string(index + 1)};
}

[[noreturn]] void throw_unknown(const OIIO::ImageSpec& spec, const std::string& format,
                                const std::string& band, const std::string& path) {
    if (has_channel_names(format))
        throw Error(path + ": no channel '" + band + "' (available: " + channel_list(spec) +
                    ", or a number from 1 to " + std::to_string(spec.nchannels) + ")");
    throw Error(path + ": no band '" + band + "' (available: 1 to " + std::to_string(spec.nchannels) + ")");
}

}  // namespace

ChannelChoice choose_channel(const OIIO::ImageSpec& spec, const std::string& format,
                             const std::string& band, const std::string& path) {
    if (band.empty()) {
        if (spec.nchannels == 1) return label(spec, format, 0);
        if (has_channel_names(format))
            throw Error(path + ": has " + std::to_string(spec.nchannels) + " channels (" +
                        channel_list(spec) + "); choose one with --band NAME");
        throw Error(path + ": has " + std::to_string(spec.nchannels) +
                    " bands; choose one with --band N");
    }
    if (is_number(band)) {
        const int number = std::stoi(band);
        if (number >= 1 && number <= spec.nchannels) return label(spec, format, number - 1);
    } else if (has_channel_names(format)) {
        for (int i = 0; i < spec.nchannels; ++i)
            if (name_of(spec, i) == band) return label(spec, format, i);
    }
    throw_unknown(spec, format, band, path);
}

}  // namespace hillshadow::io
