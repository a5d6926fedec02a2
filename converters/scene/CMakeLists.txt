# vmrd::scene: the synthetic scene engine (docs/synthetic-data.md): object models from URDF
# (urdfdom), scene physics (Bullet) and composition (Eigen), the software rasterizer (OpenCV
# images), URDF scene export and the dataset generator behind `vmrd synth`. Depends on vmrd::core,
# Eigen and OpenCV core (public), urdfdom, Bullet, pugixml and OpenCV imgproc/imgcodecs (private).
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(urdfdom REQUIRED)
find_package(Bullet REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)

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

vmrd_library(vmrd_scene vmrd scene
  src/object_model.cpp src/object_variants.cpp src/physics.cpp src/raster.cpp src/scene.cpp
  src/scene_urdf.cpp src/shadow.cpp src/synth.cpp
  ${builtin_source})
target_link_libraries(vmrd_scene PUBLIC vmrd::core Eigen3::Eigen opencv_core
                                 PRIVATE opencv_imgproc opencv_imgcodecs urdfdom::urdfdom_model
                                         pugixml::pugixml ${BULLET_LIBRARIES})
target_include_directories(vmrd_scene SYSTEM PRIVATE ${BULLET_INCLUDE_DIRS})
