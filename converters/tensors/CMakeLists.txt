# vmrd::tensors: the training tensors in one HDF5 file (docs/tensors.md), written and read.
# Depends on vmrd::core, OpenCV (core public; imgcodecs, imgproc private) and HDF5 (private).
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(HDF5 REQUIRED COMPONENTS CXX)
vmrd_library(vmrd_tensors vmrd tensors src/tensors.cpp)
target_link_libraries(vmrd_tensors PUBLIC vmrd::core opencv_core
                                   PRIVATE opencv_imgproc opencv_imgcodecs ${HDF5_CXX_LIBRARIES})
target_include_directories(vmrd_tensors SYSTEM PRIVATE ${HDF5_INCLUDE_DIRS})
