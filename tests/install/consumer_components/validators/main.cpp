// vmrd::validators alone: the findings of a dataset.
#include <iostream>

#include "vmrd/validators/validate.hpp"

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  const vmrd::validators::ValidationReport report = vmrd::validators::validate_dataset(argv[1]);
  std::cout << "validators: " << report.findings.size() << " findings\n";
  return 0;
}
