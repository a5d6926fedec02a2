# vmrn::metrics: the predictions file (docs/evaluation.md) and the published metrics (mAP, Rel.,
# Obj. Rec., Obj. Prec., Img.). Depends on vmrd::core and nlohmann_json (private) only.
find_package(nlohmann_json REQUIRED)
add_library(vmrn_metrics src/metrics.cpp src/metrics_json.cpp src/predictions.cpp)
add_library(vmrn::metrics ALIAS vmrn_metrics)
set_target_properties(vmrn_metrics PROPERTIES EXPORT_NAME metrics POSITION_INDEPENDENT_CODE ON)
vmrd_target_defaults(vmrn_metrics)
target_include_directories(vmrn_metrics PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(vmrn_metrics PUBLIC vmrd::core PRIVATE nlohmann_json::nlohmann_json)
install(TARGETS vmrn_metrics EXPORT vmrnTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/vmrn DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
