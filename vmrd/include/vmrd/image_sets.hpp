// Split lists (ImageSets/Main/<name>.txt): one image id a line.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace vmrd {

// Ids in file order. Blank lines are skipped and white space around an id is ignored; an id with
// white space inside is a ParseError at its line and column. Duplicates are kept (the validator
// reports them).
std::vector<std::string> parse_image_set(std::string_view text, const std::string& path);
std::vector<std::string> read_image_set(const std::filesystem::path& path);

std::string format_image_set(const std::vector<std::string>& ids);
void write_image_set(const std::filesystem::path& path, const std::vector<std::string>& ids,
                     bool durable = true);

}  // namespace vmrd
