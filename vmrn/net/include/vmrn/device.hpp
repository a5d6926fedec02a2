// Where the network runs: the CPU, or a CUDA GPU when this libtorch was built with CUDA and one is
// visible. The same code runs on both: the network, its batches and its checkpoints are moved to
// the device; detection output, NMS and the pair lists stay on the CPU (they are small).
#pragma once

#include <string>

#include <c10/core/Device.h>

#include "vmrn/batch.hpp"

namespace vmrn {

// "auto" (CUDA when available, else the CPU), "cpu", "cuda" or "cuda:N". Throws
// std::invalid_argument for another name, and for a CUDA device when libtorch has no CUDA or
// sees no GPU ("cuda: no CUDA device is available (this libtorch sees 0 GPUs)"), or fewer GPUs
// than N + 1.
c10::Device resolve_device(const std::string& name);

// The devices resolve_device accepts, for --help.
const char* device_help();

// The batch with every tensor on `device` (the same tensors when they are there already).
Batch to_device(const Batch& batch, const c10::Device& device);

// Sets libtorch's intra-op threads: `threads`, or every core when it is 0 or less.
void set_threads(int threads);

}  // namespace vmrn
