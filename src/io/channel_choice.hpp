// Which channel of a multi-channel raster read_dem takes, from the --band argument.
#pragma once

#include <string>

#include <OpenImageIO/imageio.h>

namespace hillshadow::io {

struct ChannelChoice {
    int index = 0;      ///< 0-based channel index for OpenImageIO
    std::string label;  ///< Dem::channel: the EXR channel name, or the 1-based band number
};

/// @param band  "" (the only channel), a 1-based number, or (OpenEXR) a channel name.
/// @exception Error  several channels and no band, or a band that does not exist.
ChannelChoice choose_channel(const OIIO::ImageSpec& spec, const std::string& format,
                             const std::string& band, const std::string& path);

}  // namespace hillshadow::io
