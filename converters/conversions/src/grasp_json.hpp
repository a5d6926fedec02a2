// The grasps of an image as the JSON writers (COCO, Label Studio) carry them: per object, its
// grasp rectangles as [x1, y1, ..., x4, y4] in the grasp file's own coordinates and order.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "vmrd/types.hpp"

namespace vmrd {

// The grasps of one image, object by object, and each grasp's line in the grasp file.
struct ImageGrasps {
  std::optional<std::vector<nlohmann::json>> grasps;  // none: the image has no grasp file
  std::vector<nlohmann::json> lines;
  bool in_order = true;
};

// The grasps of each object of `ann` (the first object with the grasp's index, as for
// relations) from ROOT/Grasps/<id> of `ds`; none when the dataset has no root or the image no
// grasp file. Where the file does not list the grasps object by object in the objects' order,
// `lines` keeps each grasp's place in the file (1-based), so that the file comes back in its
// order. Grasps naming an index no object has are counted in `dangling_grasps`. A bad grasp file
// is a ParseError with its line and column.
ImageGrasps image_grasps(const Dataset& ds, const std::string& id, const Annotation& ann,
                         std::size_t& dangling_grasps);

}  // namespace vmrd
