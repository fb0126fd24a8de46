// Whole numbers read from JSON files. nlohmann's get<int>() converts a fractional or huge number
// with a plain cast, which is undefined behaviour for out-of-range values; readers of files use
// json_integer instead, which refuses them.
//
//   r.day = json_integer<int>(j.at("day"));  // 1e300, 2.5, -1 into unsigned, "3": icub::Error
#pragma once

#include <concepts>
#include <cstdint>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>

#include "common/error.hpp"

namespace icub {

// Throws icub::Error (no field: the caller names it) unless `json` is an integer within T's range.
template <std::integral T>
requires(!std::same_as<T, bool>) T json_integer(const nlohmann::json& json) {
  if (json.is_number_unsigned()) {
    if (const auto value = json.get<std::uint64_t>(); std::in_range<T>(value)) return T(value);
  } else if (json.is_number_integer()) {
    if (const auto value = json.get<std::int64_t>(); std::in_range<T>(value)) return T(value);
  }
  throw Error("expected a whole number in [" + std::to_string(std::numeric_limits<T>::min()) +
              ", " + std::to_string(std::numeric_limits<T>::max()) + "], got " +
              json.dump().substr(0, 40));
}

}  // namespace icub
