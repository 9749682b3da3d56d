#include "staralgo/core/version.h"

namespace staralgo {

const char* version() noexcept { return STARALGO_VERSION; }

}  // namespace staralgo
