# vmrn::report: what is read from a run folder without running the network: the training log and
# curves (curves.png), the comparison of runs, the run report (report.md with its pictures) and
# pictures of predictions. Depends on vmrn::metrics, vmrd::pictures, OpenCV and nlohmann_json
# (private); not on libtorch.
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(nlohmann_json REQUIRED)
vmrd_library(vmrn_report vmrn report src/curves.cpp src/prediction_picture.cpp src/report.cpp)
target_link_libraries(vmrn_report PUBLIC vmrn::metrics vmrd::pictures opencv_core
                                  PRIVATE opencv_imgproc opencv_imgcodecs
                                          nlohmann_json::nlohmann_json)
