# vmrn::metrics: the predictions file (docs/evaluation.md) and the published metrics (mAP, Rel.,
# Obj. Rec., Obj. Prec., Img.). Depends on vmrd::core and nlohmann_json (private) only.
find_package(nlohmann_json REQUIRED)
vmrd_library(vmrn_metrics vmrn metrics src/metrics.cpp src/metrics_json.cpp src/predictions.cpp)
target_link_libraries(vmrn_metrics PUBLIC vmrd::core PRIVATE nlohmann_json::nlohmann_json)
