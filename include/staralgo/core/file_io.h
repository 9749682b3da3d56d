// Reading whole text files at the API boundary (data tables, maps, graphs, scenarios).
#pragma once

#include <string>

namespace staralgo {

/// The whole file as bytes. Throws ParseError "<path>: cannot open file" when it cannot be read.
std::string read_text_file(const std::string& path);

}  // namespace staralgo
