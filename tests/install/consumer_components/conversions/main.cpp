// vmrd::conversions alone: a dataset through COCO and back.
#include <iostream>

#include "vmrd/conversions/coco.hpp"
#include "vmrd/dataset.hpp"

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  const vmrd::Dataset dataset = vmrd::load_dataset(argv[1]);
  vmrd::ConversionReport report;
  const std::string json = vmrd::format_coco(dataset, report);
  const vmrd::Dataset back = vmrd::parse_coco(json, "coco.json", report);
  std::cout << "conversions: " << back.ids.size() << " images through COCO\n";
  return 0;
}
