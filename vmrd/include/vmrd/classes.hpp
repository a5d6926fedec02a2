// Class lists and class names.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace vmrd {

// The 31 VMRD classes in the reference order (the reference's index 0, background, is not
// included: position 0 here is "box").
const std::vector<std::string>& vmrd_classes();

// A class name as compared: white space trimmed, ASCII letters lower-cased.
std::string class_key(std::string_view name);

// classes.txt: one class per line, in order. Blank lines at the end are ignored; a blank line
// elsewhere or a class named twice is a ParseError with its line.
std::vector<std::string> read_class_file(const std::filesystem::path& path);

// The class list of a dataset: ROOT/classes.txt when it exists (then `from_file` is set), else
// the 31 VMRD classes.
std::vector<std::string> load_class_list(const std::filesystem::path& root,
                                         bool* from_file = nullptr);

// Position of `name` (compared with class_key) in `classes`, or -1.
int class_position(const std::vector<std::string>& classes, std::string_view name);

}  // namespace vmrd
