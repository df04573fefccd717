#pragma once

namespace auvplan {
// "0.1.0"
const char* version_string() noexcept;
// The git revision the library was built from ("unknown" outside a checkout).
const char* git_revision() noexcept;
}  // namespace auvplan
