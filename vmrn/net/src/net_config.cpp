#include "vmrn/net_config.hpp"

#include <stdexcept>

namespace vmrn {

std::vector<std::string> config_names() {
  return {"compact", "vgg16"};
}

NetConfig make_config(std::string_view name, int num_classes, int image_size) {
  if (num_classes < 1) throw std::invalid_argument("a network needs at least one class");
  NetConfig c;
  c.name = std::string(name);
  c.num_classes = num_classes;
  c.image_size = image_size;
  if (name == "vgg16") {
    // conv11_2 (3x3, no padding) needs a 3-cell map: 268 pixels is the smallest input.
    if (image_size < 268) throw std::invalid_argument("vgg16 needs images of at least 268 pixels");
    c.relation_branch_channels = 128;
    c.relation_fc = 2048;
  } else if (name == "compact") {
    if (image_size < 16) throw std::invalid_argument("compact needs images of at least 16 pixels");
    c.relation_branch_channels = 32;
    c.relation_fc = 256;
  } else {
    throw std::invalid_argument("unknown network config '" + std::string(name) +
                                "' (compact or vgg16)");
  }
  return c;
}

}  // namespace vmrn
