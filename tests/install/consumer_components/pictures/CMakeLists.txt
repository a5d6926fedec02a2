find_package(vmrd REQUIRED COMPONENTS pictures)
add_executable(use_pictures main.cpp)
target_compile_features(use_pictures PRIVATE cxx_std_20)
target_link_libraries(use_pictures PRIVATE vmrd::pictures)
