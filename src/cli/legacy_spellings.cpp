#include "cli/legacy_spellings.hpp"

#include <map>

namespace hillshadow::cli {

std::vector<std::string> translate_gdal_spellings(int argc, char** argv) {
    static const std::map<std::string, std::string> kSpellings = {
        {"-of", "--of"},   {"-co", "--co"},   {"-az", "--grid-azimuth"},  {"-alt", "--altitude"},
        {"-alg", "--alg"}, {"-compute_edges", "--compute-edges"},
        {"-multidirectional", "--multidirectional"}, {"-combined", "--combined"},
        {"-igor", "--igor"}, {"-b", "--band"},
    };
    std::vector<std::string> args;
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        const auto it = kSpellings.find(arg);
        args.push_back(it == kSpellings.end() ? arg : it->second);
        if (arg == "--") {  // everything after "--" is positional
            for (++i; i < argc; ++i) args.emplace_back(argv[i]);
        }
    }
    return args;
}

std::string retired_spelling_hint(int argc, char** argv) {
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        if (arg == "--") break;
        const std::string name = arg.substr(0, arg.find('='));
        if (name == "--az")
            return "--az is not an option: use --azimuth for a true azimuth, or -az (--grid-azimuth) for gdaldem's grid azimuth";
        if (name == "--alt") return "--alt is not an option: use --altitude (or gdaldem's -alt)";
    }
    return "";
}

}  // namespace hillshadow::cli
