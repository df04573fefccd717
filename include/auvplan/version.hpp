#pragma once

namespace auvplan {
// "0.1.0": the project's VERSION in CMakeLists.txt, the one source of the version.
const char* version_string() noexcept;
int version_major() noexcept;
int version_minor() noexcept;
int version_patch() noexcept;
// The git revision the library was built from ("unknown" outside a checkout).
const char* git_revision() noexcept;
}  // namespace auvplan
