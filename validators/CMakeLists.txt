# vmrd::validators: the named checks of docs/validation.md, their findings and the safe fixes.
# Depends on vmrd::core only.
vmrd_library(vmrd_validators vmrd validators src/finding.cpp src/fix.cpp src/report_json.cpp
  src/validate.cpp)
target_link_libraries(vmrd_validators PUBLIC vmrd::core)
