find_package(vmrd REQUIRED COMPONENTS scene)
add_executable(use_scene main.cpp)
target_compile_features(use_scene PRIVATE cxx_std_20)
target_link_libraries(use_scene PRIVATE vmrd::scene)
