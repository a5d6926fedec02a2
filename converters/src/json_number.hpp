// A coordinate as the JSON writers (COCO, scene graphs) write it: integral values as JSON
// integers, so that files read as COCO's usual integers, others as doubles (nlohmann writes the
// shortest form that reads back exactly).
#pragma once

#include <cmath>
#include <cstdint>

#include <nlohmann/json.hpp>

namespace vmrd {

inline nlohmann::json json_number(double v) {
  if (std::isfinite(v) && v == std::floor(v) && std::fabs(v) < 9007199254740992.0) {
    return nlohmann::json(static_cast<std::int64_t>(v));
  }
  return nlohmann::json(v);
}

}  // namespace vmrd
