// A table written to standard output, or atomically to a file (cli/table_output.hpp).
#include "cli/table_output.hpp"

#include <cstdio>
#include <fstream>

#include "cli/json.hpp"
#include "hillshadow/error.hpp"
#include "io/atomic_file.hpp"

namespace hillshadow::cli {

std::string csv_quoted(const std::string& s) {
    if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
    std::string out = "\"";
    for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
    return out + "\"";
}

std::string json_quoted(const std::string& s) {
    const std::string o = JsonObject().string("k", s).str();  // {"k": "..."}
    return o.substr(6, o.size() - 7);
}

void write_table(const std::string& text, const std::string& path) {
    if (path.empty() || path == "-") {
        if (std::fwrite(text.data(), 1, text.size(), stdout) != text.size() || std::fflush(stdout) != 0)
            throw Error("standard output: write error");
        return;
    }
    io::PendingOutput pending(path);
    {
        std::ofstream f(pending.temp_path(), std::ios::binary | std::ios::trunc);
        f << text;
        f.flush();
        if (!f) throw Error(path + ": write error");
    }
    pending.commit();
}

}  // namespace hillshadow::cli
