// An Object in one line, for tests that write annotations by hand.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "vmrd/types.hpp"

namespace vmrd::testing {

inline Object object(const std::string& name, int index, Box box, std::vector<int> parents = {},
                     std::vector<int> children = {}) {
  Object o;
  o.name = name;
  o.index = index;
  o.box = box;
  o.parents = std::move(parents);
  o.children = std::move(children);
  return o;
}

}  // namespace vmrd::testing
