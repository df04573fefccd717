#include "auvplan/optimise/strategy_factory.hpp"

#include <string>

#include "auvplan/optimise/boa_strategy.hpp"
#include "auvplan/optimise/jaya_strategy.hpp"
#include "auvplan/optimise/sboa_strategy.hpp"
#include "auvplan/optimise/sswo_strategy.hpp"
#include "auvplan/optimise/woa_strategy.hpp"

namespace auvplan::optimise {

Expected<std::unique_ptr<Strategy>> make_strategy(std::string_view name) {
  if (name == "sboa") return std::unique_ptr<Strategy>(std::make_unique<SboaStrategy>());
  if (name == "mosboa") return std::unique_ptr<Strategy>(std::make_unique<SboaStrategy>(SboaOptions{}, "mosboa"));
  if (name == "woa") return std::unique_ptr<Strategy>(std::make_unique<WoaStrategy>());
  if (name == "jaya") return std::unique_ptr<Strategy>(std::make_unique<JayaStrategy>());
  if (name == "boa") return std::unique_ptr<Strategy>(std::make_unique<BoaStrategy>());
  if (name == "sswo") return std::unique_ptr<Strategy>(std::make_unique<SswoStrategy>());
  return fail(ErrorCode::invalid_argument,
              "unknown strategy '" + std::string(name) + "', expected sboa, woa, jaya, boa, sswo or mosboa",
              "make_strategy", "name");
}

}  // namespace auvplan::optimise
