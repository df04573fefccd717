// Internal to the scenario parser: number literals a double cannot hold (1e999, -2e308). JSON
// allows them, nlohmann::json refuses them with a parse error that names only a byte offset; the
// scenario reports them as it reports every other problem, by the JSON path of their field.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace auvplan::detail {

struct OverflowingNumber {
  std::string field;  // JSON path of the value ("region.depth_max_m", "hazards[1].lon_deg", "" for the root)
  std::string literal;  // the number as written
};

// Finds every number literal of `text` beyond the range of a double and replaces it by `null`, so
// that the rest of the document can still be parsed and checked. Stops at the first other syntax
// error (the caller's parse reports it). At most `limit` numbers are replaced.
std::vector<OverflowingNumber> replace_overflowing_numbers(std::string& text, std::size_t limit = 100);

}  // namespace auvplan::detail
