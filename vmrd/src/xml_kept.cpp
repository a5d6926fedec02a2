// The order of the nodes an annotation keeps (ExtraElement): the order the writer writes them in.
#include "vmrd/xml_io.hpp"

#include <algorithm>
#include <iterator>
#include <limits>
#include <string_view>
#include <utility>
#include <vector>

#include "xml_common.hpp"

namespace vmrd {

namespace {

// Where the writer puts a node of this anchor among the others of its parent: (rank of the anchor,
// then the object position or, in <father>/<children>, the <num> position). Anchors the writer
// does not know come last, as it writes them.
std::pair<int, int> write_order(const ExtraElement& x, bool in_object) {
  static constexpr std::string_view object_order[] = {"",
                                                      "name/",
                                                      "name",
                                                      "pose/",
                                                      "pose",
                                                      "truncated/",
                                                      "truncated",
                                                      "difficult/",
                                                      "difficult",
                                                      "bndbox/",
                                                      "bndbox/xmin/",
                                                      "bndbox/xmin",
                                                      "bndbox/ymin/",
                                                      "bndbox/ymin",
                                                      "bndbox/xmax/",
                                                      "bndbox/xmax",
                                                      "bndbox/ymax/",
                                                      "bndbox/ymax",
                                                      "bndbox",
                                                      "index/",
                                                      "index",
                                                      "father/",
                                                      "father",
                                                      "children/",
                                                      "children"};
  static constexpr std::string_view annotation_order[] = {"",
                                                          "folder/",
                                                          "folder",
                                                          "filename/",
                                                          "filename",
                                                          "size/",
                                                          "size/width/",
                                                          "size/width",
                                                          "size/height/",
                                                          "size/height",
                                                          "size/depth/",
                                                          "size/depth",
                                                          "size",
                                                          "object"};
  const std::string_view after = x.after;
  if (in_object) {
    for (std::string_view list : {std::string_view("father/"), std::string_view("children/")}) {
      if (after.substr(0, list.size()) != list) continue;
      // "father/K/" (inside the K-th <num>) comes just before "father/K" (after it); an anchor
      // with no K, at the end of the list, as the writer puts it.
      const int rank = list == "father/" ? 21 : 23;
      int k = 0;
      std::size_t i = list.size();
      for (; i < after.size() && after[i] >= '0' && after[i] <= '9' && k < 1000000; ++i) {
        k = k * 10 + (after[i] - '0');
      }
      const bool inside = i + 1 == after.size() && after[i] == '/';
      if (i == list.size() || (i != after.size() && !inside)) {
        return {rank, std::numeric_limits<int>::max()};
      }
      return {rank, 2 * k - (inside ? 1 : 0)};
    }
    for (std::size_t i = 0; i < std::size(object_order); ++i) {
      if (after == object_order[i]) return {static_cast<int>(i), 0};
    }
    return {1000, 0};
  }
  for (std::size_t i = 0; i < std::size(annotation_order); ++i) {
    if (after == annotation_order[i]) return {static_cast<int>(i), x.object_position};
  }
  return {1000, 0};
}

}  // namespace

namespace xml_detail {

void sort_in_write_order(std::vector<ExtraElement>& extra, bool in_object) {
  if (extra.size() < 2) return;
  std::stable_sort(extra.begin(), extra.end(), [&](const ExtraElement& a, const ExtraElement& b) {
    return write_order(a, in_object) < write_order(b, in_object);
  });
}

}  // namespace xml_detail

void sort_kept_nodes(Annotation& annotation) {
  xml_detail::sort_in_write_order(annotation.extra, false);
  for (Object& o : annotation.objects) xml_detail::sort_in_write_order(o.extra, true);
}

}  // namespace vmrd
