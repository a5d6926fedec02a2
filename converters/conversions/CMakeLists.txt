# vmrd::conversions: COCO, LabelImg VOC, scene graphs and REGRAD (docs/conversions.md), and the
# dataset writer they share. Depends on vmrd::core and nlohmann_json (private).
find_package(nlohmann_json REQUIRED)
vmrd_library(vmrd_conversions vmrd conversions
  src/coco.cpp src/dataset_writer.cpp src/labelimg.cpp src/regrad.cpp src/scene_graph.cpp)
target_link_libraries(vmrd_conversions PUBLIC vmrd::core
                                       PRIVATE nlohmann_json::nlohmann_json)
