find_package(vmrd REQUIRED COMPONENTS tensors)
add_executable(use_tensors main.cpp)
target_compile_features(use_tensors PRIVATE cxx_std_20)
target_link_libraries(use_tensors PRIVATE vmrd::tensors)
