// Paths of the project's shipped data for tests.
#pragma once
#include <string>
namespace staralgo::test {
inline std::string data_path(const std::string& rel) { return std::string(STARALGO_DATA_DIR) + "/" + rel; }
}  // namespace staralgo::test
