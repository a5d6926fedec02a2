// Prints the number of images and objects of a dataset and the metrics of empty predictions on
// it, using only the installed vmrd::core and vmrn::metrics.
#include <iostream>

#include "vmrd/dataset.hpp"
#include "vmrd/relation_graph.hpp"
#include "vmrn/metrics/metrics.hpp"

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  const vmrd::Dataset ds = vmrd::load_dataset(argv[1]);
  std::size_t objects = 0;
  for (const auto& a : ds.annotations) objects += a.objects.size();
  const vmrn::Metrics m = vmrn::evaluate(ds, vmrn::Predictions{});
  std::cout << ds.ids.size() << " images, " << objects << " objects, " << m.gt_pairs
            << " ground-truth pairs\n";
  return 0;
}
