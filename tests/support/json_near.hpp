// Compares a JSON value with an expected one: every key of `expected` must be in `actual`
// (extra keys are allowed), numbers within 1e-9, everything else equal.
#pragma once

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <string>

namespace vmrd::testing {

inline void expect_near_json(const nlohmann::json& actual, const nlohmann::json& expected,
                             const std::string& path = "") {
  if (expected.is_object()) {
    ASSERT_TRUE(actual.is_object()) << path;
    for (const auto& [key, value] : expected.items()) {
      ASSERT_TRUE(actual.contains(key)) << path << "." << key;
      expect_near_json(actual[key], value, path + "." + key);
    }
  } else if (expected.is_number()) {
    ASSERT_TRUE(actual.is_number()) << path << ": " << actual.dump();
    EXPECT_NEAR(actual.get<double>(), expected.get<double>(), 1e-9) << path;
  } else {
    EXPECT_EQ(actual, expected) << path;
  }
}

}  // namespace vmrd::testing
