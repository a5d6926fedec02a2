// The JSON readers' checks (COCO, Label Studio): each value's type and range, failing with a
// vmrd::ParseError that names the source and the entry (`annotations[17]: "bbox" must be four
// numbers`), so that no reader lets a library exception or a nonsense number through.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "vmrd/error.hpp"

namespace vmrd {

// Largest coordinate magnitude read: far beyond any image, and small enough that the box
// arithmetic cannot overflow.
constexpr double kMaxCoordinate = 1e9;

class JsonReader {
 public:
  explicit JsonReader(const std::string& source) : source_(source) {}

  [[noreturn]] void fail(const std::string& at, const std::string& what) const {
    throw ParseError(source_, 0, 0, at.empty() ? what : at + ": " + what);
  }

  const nlohmann::json* find(const nlohmann::json& obj, const char* key) const {
    const auto it = obj.find(key);
    return it == obj.end() || it->is_null() ? nullptr : &*it;
  }
  // `key` of `obj`; missing, "has no "key"" (with `in`, the object's name: ""in" has no "key"").
  const nlohmann::json& require(const nlohmann::json& obj, const char* key, const std::string& at,
                                const char* in = nullptr) const {
    const nlohmann::json* v = find(obj, key);
    if (!v) {
      fail(at, (in ? "\"" + std::string(in) + "\" " : std::string()) + "has no \"" + key + "\"");
    }
    return *v;
  }
  const nlohmann::json& object(const nlohmann::json& v, const std::string& name,
                               const std::string& at) const {
    if (!v.is_object()) fail(at, "\"" + name + "\" must be an object");
    return v;
  }
  const nlohmann::json& array(const nlohmann::json& v, const std::string& name,
                              const std::string& at) const {
    if (!v.is_array()) fail(at, "\"" + name + "\" must be an array");
    return v;
  }
  std::int64_t integer(const nlohmann::json& v, const std::string& name,
                       const std::string& at) const {
    if (v.is_number_integer()) {
      if (v.is_number_unsigned() && v.get<std::uint64_t>() > static_cast<std::uint64_t>(INT64_MAX))
        fail(at, "\"" + name + "\" is out of range");
      return v.get<std::int64_t>();
    }
    if (v.is_number_float()) {
      const double d = v.get<double>();
      if (std::isfinite(d) && d == std::floor(d) && std::fabs(d) < 9007199254740992.0) {
        return static_cast<std::int64_t>(d);
      }
    }
    fail(at, "\"" + name + "\" must be an integer");
  }
  int small_integer(const nlohmann::json& v, const std::string& name, const std::string& at) const {
    const std::int64_t n = integer(v, name, at);
    if (n < INT32_MIN || n > INT32_MAX) fail(at, "\"" + name + "\" is out of range");
    return static_cast<int>(n);
  }
  double real(const nlohmann::json& v, const std::string& name, const std::string& at) const {
    if (!v.is_number()) fail(at, "\"" + name + "\" must be a number");
    const double d = v.get<double>();
    if (!std::isfinite(d) || std::fabs(d) > kMaxCoordinate) {
      fail(at, "\"" + name + "\" is out of range");
    }
    return d;
  }
  std::string string(const nlohmann::json& v, const std::string& name,
                     const std::string& at) const {
    if (!v.is_string()) fail(at, "\"" + name + "\" must be a string");
    return v.get<std::string>();
  }
  bool flag(const nlohmann::json& v, const std::string& name, const std::string& at) const {
    if (v.is_boolean()) return v.get<bool>();
    const std::int64_t n = integer(v, name, at);
    if (n != 0 && n != 1) fail(at, "\"" + name + "\" must be 0 or 1");
    return n == 1;
  }
  std::vector<int> int_list(const nlohmann::json& v, const std::string& name,
                            const std::string& at) const {
    if (!v.is_array()) fail(at, "\"" + name + "\" must be an array of integers");
    std::vector<int> out;
    for (const nlohmann::json& x : v) out.push_back(small_integer(x, name, at));
    return out;
  }

  // `key` of `obj`, an array.
  const nlohmann::json& array_of(const nlohmann::json& obj, const char* key,
                                 const std::string& at) const {
    return array(require(obj, key, at), key, at);
  }
  std::array<double, 4> four(const nlohmann::json& v, const std::string& name,
                             const std::string& at) const {
    if (!v.is_array() || v.size() != 4) fail(at, "\"" + name + "\" must be four numbers");
    std::array<double, 4> out{};
    for (std::size_t k = 0; k < 4; ++k) {
      if (!v[k].is_number()) fail(at, "\"" + name + "\" must be four numbers");
      out[k] = real(v[k], name, at);
    }
    return out;
  }

 private:
  const std::string& source_;
};

}  // namespace vmrd
