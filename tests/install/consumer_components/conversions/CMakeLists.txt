find_package(vmrd REQUIRED COMPONENTS conversions)
add_executable(use_conversions main.cpp)
target_compile_features(use_conversions PRIVATE cxx_std_20)
target_link_libraries(use_conversions PRIVATE vmrd::conversions)
