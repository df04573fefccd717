#include "auvplan/version.hpp"

#ifndef AUVPLAN_GIT_REVISION
#define AUVPLAN_GIT_REVISION "unknown"
#endif

namespace auvplan {
const char* version_string() noexcept { return AUVPLAN_VERSION; }
int version_major() noexcept { return AUVPLAN_VERSION_MAJOR; }
int version_minor() noexcept { return AUVPLAN_VERSION_MINOR; }
int version_patch() noexcept { return AUVPLAN_VERSION_PATCH; }
const char* git_revision() noexcept { return AUVPLAN_GIT_REVISION; }
}  // namespace auvplan
