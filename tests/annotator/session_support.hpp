// What the annotator's tests share: a copy of the sample dataset to edit, and a refusal's text.
#pragma once

#include <filesystem>
#include <functional>
#include <string>

#include "support/temp_dir.hpp"
#include "vmrd/annotator/session.hpp"

namespace vmrd::annotator::test_support {

// A copy of tests/data/sample in `dir`/ds. Its 00001: 3 pen [150 220 360 245] on 1 notebook
// [120 140 380 330]; 2 apple.
inline std::filesystem::path copy_sample(const vmrd::testing::TempDir& dir) {
  const std::filesystem::path root = dir / "ds";
  std::filesystem::copy(vmrd::testing::test_data_dir() / "sample", root,
                        std::filesystem::copy_options::recursive);
  return root;
}

// The message of the Refused that `f` throws, or "not refused".
inline std::string refusal(const std::function<void()>& f) {
  try {
    f();
  } catch (const Refused& e) {
    return e.what();
  }
  return "not refused";
}

}  // namespace vmrd::annotator::test_support
