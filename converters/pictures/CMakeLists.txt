# vmrd::pictures: every picture the project writes goes through it (docs/api.md). Depends on
# vmrd::core and OpenCV (core public; imgproc, imgcodecs, plot private).
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs plot)
vmrd_library(vmrd_pictures vmrd pictures src/drawing.cpp src/plot.cpp src/png.cpp src/render.cpp
                           src/tree_layout.cpp)
target_link_libraries(vmrd_pictures PUBLIC vmrd::core opencv_core
                                    PRIVATE opencv_imgproc opencv_imgcodecs opencv_plot)
