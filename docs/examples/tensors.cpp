// docs/examples/tensors.cpp: a dataset written as training tensors, then read back one batch.
#include <iostream>

#include "vmrd/tensors/tensors.hpp"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: example_tensors DATASET OUTPUT.h5\n";
    return 2;
  }
  try {
    vmrd::TensorExportOptions options;
    options.split = "trainval";
    options.size = 64;
    options.force = true;  // replace OUTPUT.h5 if it exists
    const vmrd::TensorExportSummary written = vmrd::export_tensors(argv[1], argv[2], options);
    std::cout << written.images << " images, " << written.objects << " objects, " << written.grasps
              << " grasps\n";

    vmrd::TensorFile file(argv[2]);  // throws naming the file if it is not ours
    // Images 0..2 only, one read per dataset; the rest of the file is not touched.
    const vmrd::TensorBatch batch = file.batch(0, 3);
    for (const vmrd::TensorSample& s : batch.samples) {
      std::cout << s.id << " (" << s.width << " x " << s.height << "): " << s.objects()
                << " objects, image " << s.image.cols << " x " << s.image.rows << "\n";
      for (std::size_t i = 0; i < s.objects(); ++i) {
        const auto& b = s.boxes[i];
        const int c = s.classes[i];  // -1: a name not in the class list
        std::cout << "  " << s.indices[i] << " " << (c < 0 ? "?" : file.classes()[c]) << " ["
                  << b[0] << ", " << b[1] << ", " << b[2] << ", " << b[3] << "] relations";
        for (std::size_t j = 0; j < s.objects(); ++j) std::cout << " " << int(s.relation(i, j));
        std::cout << "\n";
      }
    }
  } catch (const std::exception& e) {
    std::cerr << e.what() << "\n";
    return 1;
  }
  return 0;
}
