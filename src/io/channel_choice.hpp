// Which channel of a multi-channel raster read_dem takes, from the --band argument. Shared by the
// libtiff reader and the OpenImageIO module, so it depends on neither library.
#pragma once

#include <string>
#include <vector>

namespace hillshadow::io {

/// The channels of an opened raster.
struct Channels {
    int count = 0;
    std::vector<std::string> names;  ///< the file's channel names, if it has any (EXR)
};

struct ChannelChoice {
    int index = 0;      ///< 0-based channel index
    std::string label;  ///< Dem::channel: the EXR channel name, or the 1-based band number
};

/// @param format  Dem::format; only "openexr" channels are chosen by name.
/// @param band    "" (the only channel), a 1-based number, or (OpenEXR) a channel name.
/// @exception Error  several channels and no band, or a band that does not exist.
ChannelChoice choose_channel(const Channels& channels, const std::string& format,
                             const std::string& band, const std::string& path);

}  // namespace hillshadow::io
