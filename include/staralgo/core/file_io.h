// Reading and writing whole text files at the API boundary (data tables, maps, graphs,
// scenarios, pictures).
#pragma once

#include <string>

namespace staralgo {

/// The whole file as bytes. Throws ParseError "<path>: cannot open file" when it cannot be read.
std::string read_text_file(const std::string& path);
/// Writes (replaces) the file. Throws Error "<path>: cannot write file" when it cannot.
void write_text_file(const std::string& path, const std::string& text);

}  // namespace staralgo
