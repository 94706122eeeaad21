// A table (CSV, JSON lines) written to standard output, or atomically to a file.
#pragma once

#include <string>

namespace hillshadow::cli {

/// A CSV field, double-quoted when it holds a comma, a quote or a line end.
std::string csv_quoted(const std::string& s);
/// A JSON string literal.
std::string json_quoted(const std::string& s);
/// To stdout when path is empty or "-", else atomically to path. @exception Error  write error.
void write_table(const std::string& text, const std::string& path);

}  // namespace hillshadow::cli
