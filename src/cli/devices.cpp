// `hillshadow devices`: the Vulkan devices --backend vulkan/auto and --device can use.
#include <cstdio>

#include "cli/commands.hpp"
#include "hillshadow/vulkan.hpp"

namespace hillshadow::cli {

namespace {

int run_devices() {
    const std::vector<VulkanDeviceInfo> devices = vulkan_devices();
    if (devices.empty()) {
        std::printf("no Vulkan device (none found, this build has no Vulkan, or HILLSHADOW_NO_VULKAN is set)\n");
        return 0;
    }
    for (const VulkanDeviceInfo& d : devices) std::printf("%d  %-10s %s\n", d.index, d.type.c_str(), d.name.c_str());
    return 0;
}

}  // namespace

Command setup_devices(CLI::App& parent) {
    CLI::App* app = parent.add_subcommand("devices", "List the Vulkan devices (for --backend vulkan and --device)");
    return {app, [] { return run_devices(); }};
}

}  // namespace hillshadow::cli
