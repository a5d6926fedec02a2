find_package(vmrd REQUIRED COMPONENTS validators)
add_executable(use_validators main.cpp)
target_compile_features(use_validators PRIVATE cxx_std_20)
target_link_libraries(use_validators PRIVATE vmrd::validators)
