// The environment of a built-in scenario, built once per test process and shared (read-only).
#pragma once

#include <map>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "auvplan/environment/builtin_scenarios.hpp"
#include "auvplan/environment/environment_builder.hpp"

namespace auvplan::testing {

inline std::shared_ptr<const Environment> builtin_environment(const std::string& name) {
  static std::map<std::string, std::shared_ptr<const Environment>> cache;
  auto& slot = cache[name];
  if (!slot) {
    auto scenario = builtin_scenario(name);
    EXPECT_TRUE(scenario.has_value()) << name;
    auto built = build_environment(*scenario);
    EXPECT_TRUE(built.has_value()) << name;
    slot = std::make_shared<const Environment>(std::move(*built));
  }
  return slot;
}

}  // namespace auvplan::testing
