// Where the network runs: the CPU, or a CUDA GPU when this libtorch was built with CUDA and one is
// visible. The same code runs on both: the network, its batches and its checkpoints are moved to
// the device; detection output, NMS and the pair lists stay on the CPU (they are small).
#pragma once

#include <string>

#include <c10/core/Device.h>

#include "vmrn/net/batch.hpp"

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

// Sets libtorch's intra-op threads: `threads`, or every core when it is 0 or less, and keeps
// OpenBLAS on the calling thread (blas_threads below).
void set_threads(int threads);

// OpenBLAS (Debian's libopenblas0-pthread, which libtorch calls for its matrix products) runs
// its own threads beside libtorch's OpenMP threads, and they wait spinning after every call: on
// 2 cores they took the cores from libtorch, and a training step of `compact` cost a quarter
// more (docs/results.md). set_threads therefore gives OpenBLAS one thread (libtorch's threads do
// the parallel work), unless OPENBLAS_NUM_THREADS is set in the environment, which then rules.
// blas_threads() is OpenBLAS's thread count now, or 0 when the BLAS in use is not OpenBLAS.
int blas_threads();

// Keeps freed memory in the process. glibc hands large freed blocks back to the system above
// thresholds that move as the program runs, and every block taken back costs a page fault per
// 4 KiB page; libtorch's many large short-lived tensors made that a fifth to a third of a
// training step here, more in some processes than in others (docs/results.md). This fixes the
// mmap threshold at 32 MiB (the largest glibc allows) and the trim threshold at 256 MiB, unless
// MALLOC_MMAP_THRESHOLD_ or MALLOC_TRIM_THRESHOLD_ is set in the environment, which then rules.
// Returns whether the thresholds were set: false without glibc (or under a sanitizer's
// allocator) or when the environment names them. Call it once, first thing.
bool keep_freed_memory();

}  // namespace vmrn
