// hillshadow's entry point: parse, dispatch to one subcommand, map errors to exit statuses
// (0 success, 1 input or runtime error, 2 usage error; see man/hillshadow.1, EXIT STATUS).
#include <algorithm>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "cli/legacy_spellings.hpp"
#include "cli/tile_context.hpp"
#include "hillshadow/error.hpp"
#include "hillshadow/io.hpp"
#include "hillshadow/version.hpp"

namespace {

constexpr int kExitError = 1;
constexpr int kExitUsage = 2;

int report(const char* kind, const std::string& message, int status) {
    std::fprintf(stderr, "%s: %s%s\n", hillshadow::kProgramName, kind, message.c_str());
    return status;
}

}  // namespace

int main(int argc, char** argv) {
    using namespace hillshadow;
    cli::set_invocation(argc, argv);
    install_interrupt_cleanup();

    CLI::App app{"Exact terrain cast shadows from DEMs (Sakalauskas' SMap ray casting).", kProgramName};
    app.set_version_flag("--version", std::string(kProgramName) + " " + kVersion);
    app.require_subcommand(1);
    const std::vector<cli::Command> commands = {cli::setup_mask(app), cli::setup_relief(app), cli::setup_series(app), cli::setup_points(app),
                                                cli::setup_horizon(app), cli::setup_skyview(app),
                                                cli::setup_sun(app), cli::setup_info(app),
                                                cli::setup_devices(app)};

    std::vector<std::string> args = cli::translate_gdal_spellings(argc, argv);
    std::reverse(args.begin(), args.end());  // CLI11 takes the arguments last first
    try {
        app.parse(args);
    } catch (const CLI::Success& e) {  // --help, --version
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        const std::string hint = cli::retired_spelling_hint(argc, argv);
        return report("error: ", hint.empty() ? std::string(e.what()) + " (see --help)" : hint, kExitUsage);
    }
    try {
        for (const cli::Command& c : commands)
            if (c.app->parsed()) return c.run();
        return report("error: ", "no command given (see --help)", kExitUsage);
    } catch (const cli::DryRunFinished&) {
        return 0;
    } catch (const UsageError& e) {
        return report("error: ", e.what(), kExitUsage);
    } catch (const Error& e) {
        return report("error: ", e.what(), kExitError);
    } catch (const std::exception& e) {
        return report("error: ", e.what(), kExitError);
    }
}
