// The library's version (CMake's PROJECT_VERSION), for bots that log what they link and for
// `staralgo --version`.
#pragma once

namespace staralgo {

/// "MAJOR.MINOR.PATCH" of this build.
const char* version() noexcept;

}  // namespace staralgo
