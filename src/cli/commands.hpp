// The subcommands of the hillshadow binary: one file each, one setup function each, which
// registers the subcommand's options on the application and returns what runs it.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <string>
#include <vector>

namespace hillshadow::cli {

struct Command {
    CLI::App* app = nullptr;
    std::function<int()> run;  ///< returns the exit status; throws hillshadow::Error on failure
};

/// `hillshadow mask`: cast-shadow mask for one sun position.
Command setup_mask(CLI::App& parent);
/// `hillshadow relief`: gdaldem hillshade's shading with exact cast shadows.
Command setup_relief(CLI::App& parent);
/// `hillshadow series`: shadows over a day, sun hours, first and last light.
Command setup_series(CLI::App& parent);
/// `hillshadow points`: shadow, sun hours, first and last light and beam at points.
Command setup_points(CLI::App& parent);
/// `hillshadow horizon`: horizon angles per pixel and direction, profiles at points.
Command setup_horizon(CLI::App& parent);
/// `hillshadow skyview`: sky-view factor, openness, the tilted surface's sky view.
Command setup_skyview(CLI::App& parent);
/// `hillshadow sun`: solar position, sunrise, transit, sunset.
Command setup_sun(CLI::App& parent);
/// `hillshadow info`: what hillshadow reads from a DEM.
Command setup_info(CLI::App& parent);
/// `hillshadow devices`: the Vulkan devices.
Command setup_devices(CLI::App& parent);

/// The whole command line as given, for provenance in written files.
const std::string& invocation();
void set_invocation(int argc, char** argv);

}  // namespace hillshadow::cli
