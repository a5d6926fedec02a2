// Prints the number of images and objects of a dataset, using only the installed vmrd::core.
#include <iostream>

#include "vmrd/dataset.hpp"
#include "vmrd/relation_graph.hpp"

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  const vmrd::Dataset ds = vmrd::load_dataset(argv[1]);
  std::size_t objects = 0;
  for (const auto& a : ds.annotations) objects += a.objects.size();
  std::cout << ds.ids.size() << " images, " << objects << " objects\n";
  return 0;
}
