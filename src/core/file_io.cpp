#include "staralgo/core/file_io.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "staralgo/core/error.h"

namespace staralgo {

std::string read_text_file(const std::string& path) {
  // A folder opens as an empty stream on Linux: say what it is instead of "malformed JSON".
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw ParseError(path + ": is a folder, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ParseError(path + ": cannot open file");
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw ParseError(path + ": read error");
  return ss.str();
}

void write_text_file(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw Error(path + ": cannot write file");
  out << text;
  out.flush();
  if (!out) throw Error(path + ": write error");
}

}  // namespace staralgo
