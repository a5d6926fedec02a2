#include "vmrn/net/device.hpp"

#include <algorithm>
#include <cstdlib>
#include <stdexcept>
#include <thread>
#if defined(__GLIBC__)
#include <malloc.h>
#endif
#if defined(__unix__)
#include <dlfcn.h>
#endif

#include <torch/cuda.h>
#include <torch/torch.h>

namespace vmrn {

c10::Device resolve_device(const std::string& name) {
  if (name == "auto")
    return torch::cuda::is_available() ? c10::Device(c10::kCUDA, 0) : c10::Device(c10::kCPU);
  if (name == "cpu") return c10::Device(c10::kCPU);
  if (name.rfind("cuda", 0) != 0)
    throw std::invalid_argument("device '" + name + "': use auto, cpu, cuda or cuda:N");
  int index = 0;
  if (name.size() > 4) {
    const std::string digits = name.substr(5);
    if (name[4] != ':' || digits.empty() || digits.size() > 3 ||
        !std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; }))
      throw std::invalid_argument("device '" + name + "': use auto, cpu, cuda or cuda:N");
    index = std::stoi(digits);
  }
  const auto gpus = static_cast<int>(torch::cuda::device_count());
  if (!torch::cuda::is_available() || gpus == 0)
    throw std::invalid_argument(name + ": no CUDA device is available (this libtorch sees 0 GPUs)");
  if (index >= gpus)
    throw std::invalid_argument(name + ": this libtorch sees " + std::to_string(gpus) +
                                (gpus == 1 ? " GPU" : " GPUs"));
  return c10::Device(c10::kCUDA, static_cast<c10::DeviceIndex>(index));
}

const char* device_help() {
  return "auto (a CUDA GPU when there is one, else the CPU; the default), cpu, cuda or cuda:N";
}

Batch to_device(const Batch& batch, const c10::Device& device) {
  Batch out;
  out.images = batch.images.to(device);
  for (const at::Tensor& t : batch.boxes) out.boxes.push_back(t.to(device));
  for (const at::Tensor& t : batch.classes) out.classes.push_back(t.to(device));
  for (const at::Tensor& t : batch.relations) out.relations.push_back(t.to(device));
  out.ids = batch.ids;
  out.indices = batch.indices;
  return out;
}

bool keep_freed_memory() {
#if defined(__GLIBC__) && !defined(__SANITIZE_ADDRESS__)
  if (std::getenv("MALLOC_MMAP_THRESHOLD_") || std::getenv("MALLOC_TRIM_THRESHOLD_")) return false;
  return mallopt(M_MMAP_THRESHOLD, 32 << 20) == 1 && mallopt(M_TRIM_THRESHOLD, 256 << 20) == 1;
#else
  return false;
#endif
}

namespace {

// An OpenBLAS function by name, or nullptr when the BLAS loaded is another one (the reference
// BLAS has none of them): looked up at run time, so that any BLAS links.
template <typename F>
F* openblas_function(const char* name) {
#if defined(__unix__)
  return reinterpret_cast<F*>(dlsym(RTLD_DEFAULT, name));
#else
  (void)name;
  return nullptr;
#endif
}

}  // namespace

void set_threads(int threads) {
  torch::set_num_threads(
      threads > 0 ? threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency())));
  if (std::getenv("OPENBLAS_NUM_THREADS")) return;
  if (auto* set = openblas_function<void(int)>("openblas_set_num_threads")) set(1);
}

int blas_threads() {
  auto* get = openblas_function<int()>("openblas_get_num_threads");
  return get ? get() : 0;
}

}  // namespace vmrn
