// vmrn::report alone: the moving average of the training curves.
#include <iostream>

#include "vmrn/report/curves.hpp"

int main() {
  const std::vector<double> ema = vmrn::exponential_moving_average({1, 2, 3}, 0.5);
  std::cout << "report: " << ema.size() << " averaged values, the last " << ema.back() << "\n";
  return 0;
}
