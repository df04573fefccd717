// make_strategy: the built-in strategies by name, with default options.
#pragma once

#include <array>
#include <memory>
#include <string_view>

#include "auvplan/config.hpp"
#include "auvplan/expected.hpp"
#include "auvplan/optimise/strategy.hpp"

namespace auvplan::optimise {

inline constexpr std::array<std::string_view, 6> builtin_strategy_names{"sboa", "woa", "jaya", "boa", "sswo", "mosboa"};

// "sboa" | "woa" | "jaya" | "boa" | "sswo" | "mosboa". "mosboa" is SBOA under its own name: the
// deterministic baseline is made by the problem (zero uncertainty), not by the optimiser.
Expected<std::unique_ptr<Strategy>> make_strategy(std::string_view name);

}  // namespace auvplan::optimise
