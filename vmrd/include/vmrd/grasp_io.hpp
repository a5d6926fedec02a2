// Grasp files (Grasps/<id>.txt): one grasp a line, `x1 y1 x2 y2 x3 y3 x4 y4 idx`, the four
// corners in order and the <index> of the object the grasp belongs to.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "vmrd/types.hpp"

namespace vmrd {

// Parses grasp lines. A final newline is fine; a blank line elsewhere, a line with other than
// nine fields, a coordinate that is not a finite number or an index that is not an integer is a
// ParseError at that line and the column of the field (fields may be separated by any white
// space). `path` is used in messages only.
std::vector<Grasp> parse_grasps(std::string_view text, const std::string& path);
std::vector<Grasp> read_grasps(const std::filesystem::path& path);

// One line per grasp, fields separated by single spaces, numbers in their shortest exact form.
std::string format_grasps(const std::vector<Grasp>& grasps);
void write_grasps(const std::filesystem::path& path, const std::vector<Grasp>& grasps,
                  bool durable = true);

}  // namespace vmrd
