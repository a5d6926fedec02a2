// vmrd::scene alone: the builtin object models.
#include <iostream>

#include "vmrd/scene/object_model.hpp"

int main() {
  std::cout << "scene: " << (vmrd::builtin_object_models().empty() ? "no" : "some")
            << " builtin object models\n";
  return 0;
}
