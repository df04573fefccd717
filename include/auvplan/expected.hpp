// Expected<T>: a value or an auvplan::Error (tl::expected until std::expected is available).
#pragma once

#include <tl/expected.hpp>

#include "auvplan/error.hpp"

namespace auvplan {

template <class T>
using Expected = tl::expected<T, Error>;

using Unexpected = tl::unexpected<Error>;

inline Unexpected fail(ErrorCode code, std::string message, std::string source = {}, std::string field = {}) {
  return Unexpected(make_error(code, std::move(message), std::move(source), std::move(field)));
}

}  // namespace auvplan
