# vmrd::core: the data model, XML/grasp/ImageSets I/O, dataset loading, relation graph and pick
# order, geometry, splits, statistics, number formatting and safe writes. Depends on the standard
# library and pugixml only.
vmrd_library(vmrd_core vmrd core
  src/classes.cpp
  src/copy.cpp
  src/dataset.cpp
  src/error.cpp
  src/file_io.cpp
  src/geometry.cpp
  src/grasp_io.cpp
  src/image_header.cpp
  src/image_sets.cpp
  src/json_text.cpp
  src/number.cpp
  src/parallel.cpp
  src/relation_graph.cpp
  src/split.cpp
  src/staged_folder.cpp
  src/stats.cpp
  src/text.cpp
  src/utf8.cpp
  src/xml_kept.cpp
  src/xml_read.cpp
  src/xml_write.cpp)
set_target_properties(vmrd_core PROPERTIES OUTPUT_NAME vmrd_core)
find_package(Threads REQUIRED)
target_link_libraries(vmrd_core PUBLIC Threads::Threads PRIVATE pugixml::pugixml)
