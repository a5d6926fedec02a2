// docs/api.md: load a dataset, then print each image's pick order.
#include <iostream>

#include "vmrd/dataset.hpp"
#include "vmrd/error.hpp"
#include "vmrd/relation_graph.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: example_pick_order DATASET\n";
    return 2;
  }
  try {
    const vmrd::Dataset ds = vmrd::load_dataset(argv[1]);
    for (std::size_t k = 0; k < ds.ids.size(); ++k) {
      std::cout << ds.ids[k] << ":";
      for (int index : vmrd::pick_sequence(ds.annotations[k])) std::cout << " " << index;
      std::cout << "\n";
    }
  } catch (const vmrd::ParseError& e) {  // path:line:col: what is wrong
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const vmrd::CycleError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
  return 0;
}
