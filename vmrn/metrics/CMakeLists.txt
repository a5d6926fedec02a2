# vmrn::metrics: the predictions file (docs/evaluation.md), the published metrics (mAP, Rel.,
# Obj. Rec., Obj. Prec., Img.), and from an image's predictions to its tree and pick order
# (pick.hpp). Depends on vmrd::core and nlohmann_json (private) only.
find_package(nlohmann_json REQUIRED)
vmrd_library(vmrn_metrics vmrn metrics src/metrics.cpp src/metrics_json.cpp src/pick.cpp
             src/predictions.cpp)
target_link_libraries(vmrn_metrics PUBLIC vmrd::core PRIVATE nlohmann_json::nlohmann_json)
