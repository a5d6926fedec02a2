find_package(vmrd REQUIRED COMPONENTS report)
add_executable(use_report main.cpp)
target_compile_features(use_report PRIVATE cxx_std_20)
target_link_libraries(use_report PRIVATE vmrn::report)
