// The training tensors of the bundled sample dataset (8 images) at 64 x 64: small enough for a
// test to train on in seconds.
#pragma once

#include <filesystem>

#include "support/temp_dir.hpp"
#include "vmrd/tensors/tensors.hpp"

namespace vmrd::testing {

// Writes them to DIR/t.h5 and returns that path.
inline std::filesystem::path sample_tensors(const vmrd::testing::TempDir& dir) {
  vmrd::TensorExportOptions tensors;
  tensors.size = 64;
  vmrd::export_tensors(vmrd::testing::test_data_dir() / "sample", dir / "t.h5", tensors);
  return dir / "t.h5";
}

}  // namespace vmrd::testing
