// docs/examples/evaluate.cpp: the published metrics of a predictions file, from C++.
#include <iostream>

#include "vmrd/dataset.hpp"
#include "vmrd/error.hpp"
#include "vmrn/metrics/metrics.hpp"
#include "vmrn/metrics/predictions.hpp"

int main(int argc, char** argv) {
  if (argc != 4) {
    std::cerr << "usage: example_evaluate DATASET SPLIT PREDICTIONS.json\n";
    return 2;
  }
  try {
    vmrd::LoadOptions load;
    load.split = argv[2];
    const vmrd::Dataset ground_truth = vmrd::load_dataset(argv[1], load);
    const vmrn::Predictions predictions = vmrn::read_predictions(argv[3]);
    vmrn::EvalOptions options;
    options.source = argv[3];  // names the file in error messages
    options.split = argv[2];
    const vmrn::Metrics m = vmrn::evaluate(ground_truth, predictions, options);
    std::cout << "mAP " << m.map.value_or(0) << ", Obj. Rec. " << m.obj_recall << ", Obj. Prec. "
              << m.obj_precision << ", Img. " << m.img_accuracy << "\n";
    for (const vmrn::ClassAp& c : m.classes) {
      if (c.ap) std::cout << "  AP " << c.name << ": " << *c.ap << "\n";
    }
  } catch (const vmrd::ParseError& e) {  // path[:line:col]: what is wrong
    std::cerr << e.what() << "\n";
    return 2;
  }
  return 0;
}
