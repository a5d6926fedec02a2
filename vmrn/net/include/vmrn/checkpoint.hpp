// Checkpoints: one file (libtorch's serialisation archive) holding the network's weights and
// buffers (batch-norm statistics, default boxes), the optimiser's state (momentum buffers,
// learning rates), the full config (as to_text gives it) and where training stands, so that a
// resumed run takes exactly the steps the uninterrupted one would have taken.
#pragma once

#include <cstdint>
#include <filesystem>

#include <torch/optim/optimizer.h>

#include "vmrn/net_config.hpp"
#include "vmrn/vmrn_model.hpp"

namespace vmrn {

struct TrainState {
  std::int64_t iteration = 0;  // optimiser steps taken
  std::uint64_t epoch = 0;     // the data loader's position (DataLoader::seek)
  std::uint64_t position = 0;
  std::uint64_t seed = 0;

  bool operator==(const TrainState&) const = default;
};

// Writes the checkpoint to a temporary file in the same folder, then renames it over `path`, so
// a crash leaves the old checkpoint or the new one. Throws std::runtime_error naming `path` when
// it cannot be written.
void save_checkpoint(const std::filesystem::path& path, VmrnImpl& net,
                     torch::optim::Optimizer& optimiser, const TrainState& state);

// The config stored in a checkpoint (to build the network before load_checkpoint). Throws
// std::runtime_error naming `path` when it is not a checkpoint.
NetConfig read_checkpoint_config(const std::filesystem::path& path);

// The loads read the tensors onto the network's device (move the network first), so a checkpoint
// written on one device loads on another.
//
// Loads weights, buffers and optimiser state into a network built from the checkpoint's config
// (and an optimiser over its parameters, of the type that was saved), and returns the training
// state. Throws std::runtime_error naming `path` when the file is not a checkpoint or its config
// differs from the network's.
TrainState load_checkpoint(const std::filesystem::path& path, VmrnImpl& net,
                           torch::optim::Optimizer& optimiser);

// Loads only the weights and buffers (for prediction), with the same checks.
void load_weights(const std::filesystem::path& path, VmrnImpl& net);

}  // namespace vmrn
