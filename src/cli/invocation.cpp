#include <string>

#include "cli/commands.hpp"

namespace hillshadow::cli {

namespace {
std::string& stored() {
    static std::string line;
    return line;
}
}  // namespace

const std::string& invocation() { return stored(); }

void set_invocation(int argc, char** argv) {
    std::string line;
    for (int i = 0; i < argc; ++i) {
        if (i) line += ' ';
        line += argv[i];
    }
    stored() = line;
}

}  // namespace hillshadow::cli
