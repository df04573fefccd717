#include "auvplan/version.hpp"

#ifndef AUVPLAN_GIT_REVISION
#define AUVPLAN_GIT_REVISION "unknown"
#endif

namespace auvplan {
const char* version_string() noexcept { return AUVPLAN_VERSION; }
const char* git_revision() noexcept { return AUVPLAN_GIT_REVISION; }
}  // namespace auvplan
