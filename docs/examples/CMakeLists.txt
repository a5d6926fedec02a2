# The examples shown in docs/ are built here so that they cannot rot.
add_executable(example_pick_order pick_order.cpp)
vmrd_target_defaults(example_pick_order)
target_link_libraries(example_pick_order PRIVATE vmrd::core)

add_executable(example_evaluate evaluate.cpp)
vmrd_target_defaults(example_evaluate)
target_link_libraries(example_evaluate PRIVATE vmrd::core vmrn::metrics)

add_executable(example_tensors tensors.cpp)
vmrd_target_defaults(example_tensors)
target_link_libraries(example_tensors PRIVATE vmrd::tensors)
