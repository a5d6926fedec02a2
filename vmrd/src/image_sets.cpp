#include "vmrd/image_sets.hpp"

#include "text.hpp"
#include "vmrd/error.hpp"
#include "vmrd/file_io.hpp"

namespace vmrd {

std::vector<std::string> parse_image_set(std::string_view text, const std::string& path) {
  std::vector<std::string> ids;
  detail::for_each_line(text, [&](int line, std::string_view content) {
    std::string_view id = detail::trim(content);
    if (id.empty()) return;
    for (std::size_t i = 0; i < id.size(); ++i) {
      if (detail::is_space(id[i])) {
        int column = static_cast<int>(id.data() - content.data() + i) + 1;
        throw ParseError(path, line, column,
                         "image id '" + std::string(id) + "' contains white space");
      }
    }
    ids.emplace_back(id);
  });
  return ids;
}

std::vector<std::string> read_image_set(const std::filesystem::path& path) {
  const std::string text = read_file(path);
  return parse_image_set(text, path.string());
}

std::string format_image_set(const std::vector<std::string>& ids) {
  std::string out;
  for (const std::string& id : ids) {
    out += id;
    out += '\n';
  }
  return out;
}

void write_image_set(const std::filesystem::path& path, const std::vector<std::string>& ids,
                     bool durable) {
  write_file_atomic(path, format_image_set(ids), durable);
}

}  // namespace vmrd
