// The training geometry: rotations by quarter turns and horizontal flips, as the reference
// training applies them (docs/format.md).
//
// In 0-based pixel coordinates of an image w wide and h high, a counter-clockwise rotation by
// q quarter turns maps
//   q=1: (x, y) -> (y, w-1-x)    q=2: (x, y) -> (w-1-x, h-1-y)    q=3: (x, y) -> (h-1-y, x)
// and a horizontal flip maps x -> w-1-x. Boxes are 1-based, so they are shifted to 0-based,
// mapped, shifted back and re-sorted to min/max; grasp corners are mapped as they are (they are
// not shifted by one). Quarter turns 1 and 3 swap the image's width and height. Relations,
// classes and everything else are unchanged.
#pragma once

#include <vector>

#include "vmrd/types.hpp"

namespace vmrd {

// q is taken modulo 4 (negative turns rotate clockwise).
Point rotate_point(Point p, ImageSize size, int quarter_turns);
Box rotate_box(const Box& box, ImageSize size, int quarter_turns);
ImageSize rotate_size(ImageSize size, int quarter_turns);

// Throws std::invalid_argument when the annotation's size is not positive.
Annotation rotate(const Annotation& annotation, int quarter_turns);
std::vector<Grasp> rotate(const std::vector<Grasp>& grasps, ImageSize size, int quarter_turns);

Point flip_point(Point p, ImageSize size);
Box flip_box(const Box& box, ImageSize size);
Annotation flip_horizontal(const Annotation& annotation);
std::vector<Grasp> flip_horizontal(const std::vector<Grasp>& grasps, ImageSize size);

}  // namespace vmrd
