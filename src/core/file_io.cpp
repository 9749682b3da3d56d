#include "staralgo/core/file_io.h"

#include <fstream>
#include <sstream>

#include "staralgo/core/error.h"

namespace staralgo {

std::string read_text_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ParseError(path + ": cannot open file");
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw ParseError(path + ": read error");
  return ss.str();
}

}  // namespace staralgo
