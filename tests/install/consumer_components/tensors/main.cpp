// vmrd::tensors alone: the training tensors of a dataset, written and read back.
#include <filesystem>
#include <iostream>

#include "vmrd/tensors/tensors.hpp"

int main(int argc, char** argv) {
  if (argc != 3) return 2;
  vmrd::TensorExportOptions options;
  options.size = 32;
  options.force = true;
  const vmrd::TensorExportSummary s = vmrd::export_tensors(argv[1], argv[2], options);
  std::cout << "tensors: " << s.images << " images, " << s.objects << " objects\n";
  return 0;
}
