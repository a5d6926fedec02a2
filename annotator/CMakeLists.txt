# vmrd::annotator: the annotation session (edits, undo/redo, atomic saves, the recovery journal),
# script mode and the drawing of the canvas, with no UI. Depends on vmrd::core, vmrd::tensors
# (export of training tensors), vmrd::pictures (the palette), vmrd::validators (the review queue
# re-runs the checks; the validators depend on vmrd::core only), vmrn::metrics (the predictions
# file of the model proposals and the label-error ranking, read_predictions and the pair labels;
# it depends on vmrd::core and nlohmann_json only, no torch, and never on the annotator),
# nlohmann_json (the findings file, privately) and OpenCV core/imgproc/imgcodecs.
#
# vmrd::annotator_window: the OpenCV window on top of it (highgui, Qt here); built only with
# VMRD_WITH_GUI, so that a build without a GUI toolkit still has everything else.
option(VMRD_WITH_GUI "Build the annotator's window (OpenCV highgui)" ON)

find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(nlohmann_json REQUIRED)

add_library(vmrd_annotator
  src/session.cpp
  src/journal.cpp
  src/script.cpp
  src/canvas.cpp
  src/keymap.cpp
  src/labeling.cpp
  src/review.cpp
  src/session_files.cpp
  src/proposals.cpp
  src/disagreements.cpp)
add_library(vmrd::annotator ALIAS vmrd_annotator)
set_target_properties(vmrd_annotator PROPERTIES EXPORT_NAME annotator POSITION_INDEPENDENT_CODE ON)
vmrd_target_defaults(vmrd_annotator)
target_include_directories(vmrd_annotator PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(vmrd_annotator PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(vmrd_annotator
  PUBLIC vmrd::core vmrd::validators vmrn::metrics opencv_core
  PRIVATE vmrd::tensors vmrd::pictures opencv_imgproc opencv_imgcodecs
          nlohmann_json::nlohmann_json)

if(VMRD_WITH_GUI)
  find_package(OpenCV REQUIRED COMPONENTS highgui)
  add_library(vmrd_annotator_window src/window.cpp src/window_input.cpp src/window_model.cpp
                                    src/window_labeling.cpp)
  add_library(vmrd::annotator_window ALIAS vmrd_annotator_window)
  vmrd_target_defaults(vmrd_annotator_window)
  target_link_libraries(vmrd_annotator_window PUBLIC vmrd::annotator
                                              PRIVATE opencv_highgui opencv_imgproc)
  # OpenCV's Qt backend drops Ctrl+key presses (Ctrl+Z/Y/S): the window reads keys from Qt itself
  # when Qt's headers are there (src/window.cpp).
  find_package(Qt5 QUIET COMPONENTS Widgets)
  if(Qt5Widgets_FOUND)
    target_link_libraries(vmrd_annotator_window PRIVATE Qt5::Widgets)
    target_compile_definitions(vmrd_annotator_window PRIVATE VMRD_QT_KEYS=1)
  else()
    message(WARNING "Qt 5 headers not found (Debian: qtbase5-dev): the annotator's window gets no "
                    "Ctrl+Z, Ctrl+Y or Ctrl+S")
  endif()
endif()
