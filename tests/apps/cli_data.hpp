// The datasets the command-line tests run on.
#pragma once

#include <filesystem>

#include "support/temp_dir.hpp"

namespace vmrd::testing {

inline const std::filesystem::path kSample = test_data_dir() / "sample";
inline const std::filesystem::path kSmall = fixtures_dir() / "vmrd-small";

}  // namespace vmrd::testing
