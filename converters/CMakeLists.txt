# vmrd::converters: object models (URDF, urdfdom), synthetic scenes (Eigen) and their rendering
# (a software rasterizer on OpenCV images), pictures of annotated images; COCO, scene graphs,
# LabelImg, REGRAD and training tensors land here too. Depends on vmrd::core, vmrn::metrics (the
# predictions file, for pictures of predictions), Eigen, OpenCV (core, imgproc, imgcodecs) and
# urdfdom.
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(urdfdom REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(HDF5 REQUIRED COMPONENTS CXX)
find_package(nlohmann_json REQUIRED)

# The builtin object models (objects/*.urdf) are compiled into the library, so that `vmrd synth`
# needs no data files at run time.
file(GLOB builtin_urdf CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/objects/*.urdf)
list(SORT builtin_urdf)
set(builtin_source ${CMAKE_CURRENT_BINARY_DIR}/builtin_objects.cpp)
add_custom_command(
  OUTPUT ${builtin_source}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${builtin_source}
          -DINPUT_DIR=${CMAKE_CURRENT_SOURCE_DIR}/objects
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_objects.cmake
  DEPENDS ${builtin_urdf} ${CMAKE_CURRENT_SOURCE_DIR}/embed_objects.cmake
  COMMENT "Embedding ${CMAKE_CURRENT_SOURCE_DIR}/objects/*.urdf"
  VERBATIM)

add_library(vmrd_converters
  src/coco.cpp
  src/dataset_writer.cpp
  src/labelimg.cpp
  src/regrad.cpp
  src/scene_graph.cpp
  src/tensors.cpp
  src/object_model.cpp
  src/raster.cpp
  src/render.cpp
  src/scene.cpp
  src/scene_urdf.cpp
  src/synth.cpp
  ${builtin_source})
add_library(vmrd::converters ALIAS vmrd_converters)
set_target_properties(vmrd_converters PROPERTIES EXPORT_NAME converters POSITION_INDEPENDENT_CODE ON)
vmrd_target_defaults(vmrd_converters)
target_include_directories(vmrd_converters PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(vmrd_converters PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(vmrd_converters
  PUBLIC vmrd::core vmrn::metrics Eigen3::Eigen opencv_core
  PRIVATE opencv_imgproc opencv_imgcodecs urdfdom::urdfdom_model pugixml::pugixml
          nlohmann_json::nlohmann_json ${HDF5_CXX_LIBRARIES})
target_include_directories(vmrd_converters SYSTEM PRIVATE ${HDF5_INCLUDE_DIRS})
# Installed as the package's "converters" component (find_package(vmrd COMPONENTS converters)),
# in its own export set: it needs vmrd::core and vmrn::metrics, which are in the other two.
install(TARGETS vmrd_converters EXPORT vmrdConvertersTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/vmrd DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
