# Writes OUTPUT: a C++ source that defines vmrd::detail::builtin_object_files(), the file name and
# text of every *.urdf file of INPUT_DIR, sorted by name. Run by converters/scene/CMakeLists.txt.
file(GLOB INPUTS ${INPUT_DIR}/*.urdf)
list(SORT INPUTS)
set(body "")
foreach(input IN LISTS INPUTS)
  get_filename_component(name ${input} NAME)
  file(READ ${input} text)
  # A raw string literal cannot hold its own delimiter; URDF never has )urdf" in it.
  string(APPEND body "    {\"${name}\", R\"urdf(${text})urdf\"},\n")
endforeach()
file(WRITE ${OUTPUT}.tmp
"// Generated from converters/objects/*.urdf by converters/embed_objects.cmake: do not edit.
#include <string_view>
#include <utility>
#include <vector>

namespace vmrd::detail {

const std::vector<std::pair<std::string_view, std::string_view>>& builtin_object_files() {
  static const std::vector<std::pair<std::string_view, std::string_view>> files = {
${body}  };
  return files;
}

}  // namespace vmrd::detail
")
file(COPY_FILE ${OUTPUT}.tmp ${OUTPUT} ONLY_IF_DIFFERENT)
file(REMOVE ${OUTPUT}.tmp)
