// Checkpoints: one file (libtorch's serialisation archive) holding the network's weights and
// buffers (batch-norm statistics, default boxes), the optimiser's state (momentum buffers,
// learning rates), the full config (as to_text gives it), where training stands and, for a run
// with --ema, the moving average of the weights, so that a resumed run takes exactly the steps
// the uninterrupted one would have taken.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

#include <torch/optim/optimizer.h>

#include "vmrn/net/net_config.hpp"
#include "vmrn/net/vmrn_model.hpp"

namespace vmrn {

struct TrainState {
  std::int64_t iteration = 0;  // optimiser steps taken
  std::uint64_t epoch = 0;     // the data loader's position (DataLoader::seek)
  std::uint64_t position = 0;
  std::uint64_t seed = 0;

  bool operator==(const TrainState&) const = default;
};

// Writes the checkpoint to a temporary file in the same folder, then renames it over `path`, so
// a crash leaves the old checkpoint or the new one. `averaged`, when given, is the run's average of
// the weights (weight_average.hpp), kept beside the trained ones. Throws std::runtime_error naming
// `path` when it cannot be written.
void save_checkpoint(const std::filesystem::path& path, VmrnImpl& net,
                     torch::optim::Optimizer& optimiser, const TrainState& state,
                     VmrnImpl* averaged = nullptr);

// The config stored in a checkpoint (to build the network before load_checkpoint). Throws
// std::runtime_error naming `path` when it is not a checkpoint.
NetConfig read_checkpoint_config(const std::filesystem::path& path);

// The loads read the tensors onto the network's device (move the network first), so a checkpoint
// written on one device loads on another.
//
// Loads weights, buffers and optimiser state into a network built from the checkpoint's config
// (and an optimiser over its parameters, of the type that was saved), and returns the training
// state; with `averaged`, the averaged weights into that network too. Throws std::runtime_error
// naming `path` when the file is not a checkpoint, its config differs from the network's, or
// `averaged` is given and the checkpoint holds none.
TrainState load_checkpoint(const std::filesystem::path& path, VmrnImpl& net,
                           torch::optim::Optimizer& optimiser, VmrnImpl* averaged = nullptr);

// Whether the checkpoint holds averaged weights (a run with --ema). Throws std::runtime_error
// naming `path` when it is not a checkpoint.
bool has_averaged_weights(const std::filesystem::path& path);

// Which weights a prediction uses: the averaged ones when the run kept them, else the trained ones
// (best); the trained ones (the last optimiser step's); or the averaged ones, which must be there.
enum class Weights { best, trained, averaged };
// The Weights of a name: "best", "trained" or "averaged" (vmrn predict and pick --weights).
// Throws std::invalid_argument for another.
Weights weights_named(const std::string& name);

// Loads only the weights and buffers (for prediction), with the same checks.
void load_weights(const std::filesystem::path& path, VmrnImpl& net, Weights which = Weights::best);

// The network of a run folder (vmrn train's RUN) ready to predict: built from RUN/checkpoint.pt's
// config, `which` weights loaded, moved to `device`. Throws as read_checkpoint_config and
// load_weights do.
Vmrn load_run_network(const std::filesystem::path& run, Weights which, const c10::Device& device);

}  // namespace vmrn
