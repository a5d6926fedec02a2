# vmrd::validators: the named checks of docs/validation.md, safe fixes and splits.
# Depends on vmrd::core only.
add_library(vmrd_validators src/finding.cpp src/fix.cpp src/split.cpp
                            src/validate.cpp)
add_library(vmrd::validators ALIAS vmrd_validators)
set_target_properties(vmrd_validators PROPERTIES EXPORT_NAME validators POSITION_INDEPENDENT_CODE ON)
vmrd_target_defaults(vmrd_validators)
target_include_directories(vmrd_validators PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(vmrd_validators PUBLIC vmrd::core)
install(TARGETS vmrd_validators EXPORT vmrdTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/vmrd DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
