# vmrd::conversions: COCO, LabelImg VOC, Label Studio, scene graphs and REGRAD
# (docs/conversions.md), and the dataset writer they share. Depends on vmrd::core and
# nlohmann_json (private).
find_package(nlohmann_json REQUIRED)
vmrd_library(vmrd_conversions vmrd conversions
  src/coco.cpp src/dataset_writer.cpp src/vmrd_json.cpp src/labelimg.cpp src/labelstudio.cpp
  src/labelstudio_read.cpp src/regrad.cpp src/scene_graph.cpp)
# Compiled on their own in a unity build: their helpers have the names of coco.cpp's.
set_source_files_properties(src/labelstudio.cpp src/labelstudio_read.cpp
                            PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
target_link_libraries(vmrd_conversions PUBLIC vmrd::core
                                       PRIVATE nlohmann_json::nlohmann_json)
