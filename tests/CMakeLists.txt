# GoogleTest suites mirroring the source folders; fuzz targets and benchmarks.
if(VMRD_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)

  # Test support: temporary folders, the random annotation generator, paths to the data.
  add_library(vmrd_test_support STATIC support/big_annotation.cpp support/random_annotation.cpp
                                       support/random_predictions.cpp support/run_command.cpp
                                       support/temp_dir.cpp)
  vmrd_target_defaults(vmrd_test_support)
  target_include_directories(vmrd_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(vmrd_test_support PUBLIC vmrd::core vmrn::metrics GTest::gtest)
  target_compile_definitions(vmrd_test_support PUBLIC
    VMRD_FIXTURES_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data/fixtures"
    VMRD_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")

  add_executable(vmrd_core_tests
    vmrd/classes_test.cpp
    vmrd/copy_test.cpp
    vmrd/dataset_test.cpp
    vmrd/error_test.cpp
    vmrd/file_io_test.cpp
    vmrd/geometry_test.cpp
    vmrd/grasp_io_test.cpp
    vmrd/image_header_test.cpp
    vmrd/image_sets_test.cpp
    vmrd/json_text_test.cpp
    vmrd/parallel_test.cpp
    vmrd/relation_graph_test.cpp
    vmrd/round_trip_test.cpp
    vmrd/split_summary_test.cpp
    vmrd/split_test.cpp
    vmrd/staged_folder_test.cpp
    vmrd/stats_json_test.cpp
    vmrd/stats_test.cpp
    vmrd/utf8_test.cpp
    vmrd/xml_io_test.cpp)
  vmrd_target_defaults(vmrd_core_tests)
  target_link_libraries(vmrd_core_tests PRIVATE vmrd_test_support GTest::gtest_main)
  gtest_discover_tests(vmrd_core_tests DISCOVERY_TIMEOUT 60)

  add_executable(vmrd_validators_tests validators/findings_test.cpp validators/fix_test.cpp
                                       validators/report_json_test.cpp
                                       validators/validate_scale_test.cpp
                                       validators/validate_test.cpp)
  vmrd_target_defaults(vmrd_validators_tests)
  target_link_libraries(vmrd_validators_tests PRIVATE vmrd_test_support vmrd::validators
                                                      GTest::gtest_main)
  gtest_discover_tests(vmrd_validators_tests DISCOVERY_TIMEOUT 60)

  add_executable(vmrn_metrics_tests vmrn/metrics/metrics_test.cpp vmrn/metrics/pick_test.cpp
                                    vmrn/metrics/predictions_test.cpp)
  vmrd_target_defaults(vmrn_metrics_tests)
  find_package(nlohmann_json REQUIRED)
  target_link_libraries(vmrn_metrics_tests PRIVATE vmrd_test_support vmrn::metrics GTest::gtest_main
                                                   nlohmann_json::nlohmann_json)
  gtest_discover_tests(vmrn_metrics_tests DISCOVERY_TIMEOUT 60)

  # The libraries of converters/: one test program each.
  find_package(urdfdom REQUIRED)
  find_package(HDF5 REQUIRED COMPONENTS CXX)  # the tensor tests edit files to be refused
  find_package(OpenCV REQUIRED COMPONENTS core imgcodecs)  # write_png's test reads it back
  add_executable(vmrd_conversions_tests
    converters/conversions/coco_test.cpp
    converters/conversions/labelimg_test.cpp
    converters/conversions/labelstudio_test.cpp
    converters/conversions/regrad_test.cpp
    converters/conversions/scene_graph_test.cpp)
  vmrd_target_defaults(vmrd_conversions_tests)
  # coco_test makes its datasets with vmrd synth and checks them with the validators.
  target_link_libraries(vmrd_conversions_tests PRIVATE vmrd_test_support vmrd::conversions
                                                       vmrd::scene vmrd::pictures vmrd::validators
                                                       nlohmann_json::nlohmann_json
                                                       GTest::gtest_main)
  gtest_discover_tests(vmrd_conversions_tests DISCOVERY_TIMEOUT 60)

  add_executable(vmrd_tensors_tests converters/tensors/tensors_test.cpp)
  vmrd_target_defaults(vmrd_tensors_tests)
  target_link_libraries(vmrd_tensors_tests PRIVATE vmrd_test_support vmrd::tensors
                                                   opencv_imgcodecs GTest::gtest_main
                                                   ${HDF5_CXX_LIBRARIES})
  target_include_directories(vmrd_tensors_tests SYSTEM PRIVATE ${HDF5_INCLUDE_DIRS})
  gtest_discover_tests(vmrd_tensors_tests DISCOVERY_TIMEOUT 60)

  add_executable(vmrd_pictures_tests converters/pictures/pictures_test.cpp
                                     converters/pictures/render_test.cpp)
  vmrd_target_defaults(vmrd_pictures_tests)
  target_link_libraries(vmrd_pictures_tests PRIVATE vmrd_test_support vmrd::pictures
                                                    opencv_imgcodecs GTest::gtest_main)
  gtest_discover_tests(vmrd_pictures_tests DISCOVERY_TIMEOUT 60)

  add_executable(vmrd_scene_tests converters/scene/object_model_test.cpp
                                  converters/scene/object_variants_test.cpp
                                  converters/scene/physics_test.cpp converters/scene/raster_test.cpp
                                  converters/scene/synth_test.cpp)
  vmrd_target_defaults(vmrd_scene_tests)
  target_link_libraries(vmrd_scene_tests PRIVATE vmrd_test_support vmrd::scene vmrd::validators
                                                 urdfdom::urdfdom_model opencv_imgcodecs
                                                 GTest::gtest_main)
  gtest_discover_tests(vmrd_scene_tests DISCOVERY_TIMEOUT 60)

  add_executable(vmrd_annotator_tests
    annotator/canvas_test.cpp
    annotator/crash_test.cpp
    annotator/keymap_test.cpp
    annotator/labeling_test.cpp
    annotator/proposals_test.cpp
    annotator/review_test.cpp
    annotator/scale_test.cpp
    annotator/script_test.cpp
    annotator/session_test.cpp)
  vmrd_target_defaults(vmrd_annotator_tests)
  target_link_libraries(vmrd_annotator_tests PRIVATE vmrd_test_support vmrd::annotator
                                                     vmrd::tensors vmrd::scene GTest::gtest_main)
  gtest_discover_tests(vmrd_annotator_tests DISCOVERY_TIMEOUT 60)

  # What a run folder says, without libtorch (vmrn::report).
  add_executable(vmrn_report_tests vmrn/report/curves_test.cpp vmrn/report/prediction_picture_test.cpp
                                   vmrn/report/report_test.cpp)
  vmrd_target_defaults(vmrn_report_tests)
  find_package(OpenCV REQUIRED COMPONENTS core imgcodecs)
  target_link_libraries(vmrn_report_tests PRIVATE vmrd_test_support vmrn::report opencv_imgcodecs
                                                  nlohmann_json::nlohmann_json GTest::gtest_main)
  gtest_discover_tests(vmrn_report_tests DISCOVERY_TIMEOUT 60)

  # The network on libtorch (vmrn::net): CPU only, each test under a minute alone. Under `ctest
  # -j` on a loaded machine, OpenMP threads that wait spinning (libgomp's default) take the cores
  # from each other and a 5 s test took over 150 s; they wait passively here, and the time limit
  # leaves room (a test is about correctness; speed is the benchmarks').
  if(VMRD_WITH_TORCH)
    add_executable(vmrn_net_tests vmrn/net/augment_test.cpp vmrn/net/bench_test.cpp
                                  vmrn/net/checkpoint_test.cpp
                                  vmrn/net/data_loader_test.cpp vmrn/net/device_test.cpp
                                  vmrn/net/op2l_test.cpp vmrn/net/predictor_test.cpp
                                  vmrn/net/ssd_test.cpp
                                  vmrn/net/trainer_test.cpp vmrn/net/vmrn_model_test.cpp
                                  vmrn/net/weight_average_test.cpp)
    vmrd_target_defaults(vmrn_net_tests)
    find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
    find_package(Torch REQUIRED)  # its imported targets are local to the folder that finds it
    target_link_libraries(vmrn_net_tests PRIVATE vmrd_test_support vmrn::net vmrd::scene
                                                 opencv_imgproc opencv_imgcodecs
                                                 nlohmann_json::nlohmann_json
                                                 GTest::gtest_main)
    gtest_discover_tests(vmrn_net_tests DISCOVERY_TIMEOUT 120
                         PROPERTIES TIMEOUT 900 ENVIRONMENT OMP_WAIT_POLICY=PASSIVE)
    # The library's precompiled <torch/torch.h> (vmrn/net/CMakeLists.txt), used again: the same
    # flags (-fPIC, as the library is compiled), so the 45 s of making one are spent once.
    target_compile_options(vmrn_net_tests PRIVATE -fPIC)
    target_precompile_headers(vmrn_net_tests REUSE_FROM vmrn_net)
    set_source_files_properties(vmrn/net/augment_test.cpp PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
    if(VMRD_BUILD_APPS)
      add_executable(vmrn_cli_tests apps/vmrn_cli_test.cpp)
      vmrd_target_defaults(vmrn_cli_tests)
      target_link_libraries(vmrn_cli_tests PRIVATE vmrd_test_support vmrd::scene vmrd::tensors
                                                   GTest::gtest_main)
      target_compile_definitions(vmrn_cli_tests PRIVATE VMRN_EXE="$<TARGET_FILE:vmrn>"
                                                        VMRD_EXE="$<TARGET_FILE:vmrd>")
      add_dependencies(vmrn_cli_tests vmrn vmrd)
      gtest_discover_tests(vmrn_cli_tests DISCOVERY_TIMEOUT 60
                           PROPERTIES TIMEOUT 900 ENVIRONMENT OMP_WAIT_POLICY=PASSIVE)
    endif()
  endif()

  if(VMRD_BUILD_APPS)
    find_package(nlohmann_json REQUIRED)
    if(NOT VMRD_WITH_TORCH)
      # A build without libtorch: vmrn's train, predict, pick and bench say what they need
      # (exit 2); report and compare are there (their tests need a trained run: vmrn_cli_tests).
      foreach(command train predict pick bench)
        add_test(NAME vmrn_${command}_needs_libtorch
                 COMMAND sh -c "\"$1\" ${command} --data x 2>&1; echo \"exit $?\"" sh
                         $<TARGET_FILE:vmrn>)
        set_tests_properties(vmrn_${command}_needs_libtorch PROPERTIES PASS_REGULAR_EXPRESSION
          "^vmrn ${command}: this vmrn was built without libtorch [^\n]*\nexit 2\n$")
      endforeach()
      add_test(NAME vmrn_compare_without_libtorch COMMAND vmrn compare --help)
      set_tests_properties(vmrn_compare_without_libtorch PROPERTIES PASS_REGULAR_EXPRESSION
                           "one picture")
    endif()
    add_executable(cli_checks_tests apps/cli_checks_test.cpp apps/suggest_test.cpp)
    vmrd_target_defaults(cli_checks_tests)
    target_link_libraries(cli_checks_tests PRIVATE vmrd_cli GTest::gtest_main)
    gtest_discover_tests(cli_checks_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 60)
    add_executable(vmrd_cli_tests
      apps/vmrd_cli_test.cpp
      apps/annotate_cli_test.cpp
      apps/convert_cli_test.cpp
      apps/findings_cli_test.cpp
      apps/fix_copy_cli_test.cpp
      apps/property_cli_test.cpp
      apps/scale_cli_test.cpp
      apps/split_cli_test.cpp
      apps/suggest_cli_test.cpp)
    vmrd_target_defaults(vmrd_cli_tests)
    target_link_libraries(vmrd_cli_tests PRIVATE vmrd_test_support vmrd_cli_json GTest::gtest_main
                                         nlohmann_json::nlohmann_json)
    target_compile_definitions(vmrd_cli_tests PRIVATE VMRD_EXE="$<TARGET_FILE:vmrd>")
    add_dependencies(vmrd_cli_tests vmrd)
    gtest_discover_tests(vmrd_cli_tests DISCOVERY_TIMEOUT 60)

    # The example of docs/api.md runs on the bundled sample, and the page shows that very file.
    add_test(NAME docs_example_pick_order
             COMMAND example_pick_order ${CMAKE_CURRENT_SOURCE_DIR}/data/sample)
    set_tests_properties(docs_example_pick_order PROPERTIES PASS_REGULAR_EXPRESSION
                         "00002: 4 3 1 2\n")
    add_test(NAME docs_snippet_matches_example
             COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DPAGE=docs/api.md
                     -DEXAMPLE=docs/examples/pick_order.cpp
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/docs_snippet_test.cmake)
    # The same for the evaluation example of docs/evaluation.md, run on its worked example.
    add_test(NAME docs_example_evaluate
             COMMAND example_evaluate ${CMAKE_CURRENT_SOURCE_DIR}/data/eval-example test
                     ${CMAKE_CURRENT_SOURCE_DIR}/data/eval-example/predictions.json)
    set_tests_properties(docs_example_evaluate PROPERTIES PASS_REGULAR_EXPRESSION
                         "mAP 0.75, Obj. Rec. 0.166667, Obj. Prec. 0.166667, Img. 0\n  AP box: 0\n")
    add_test(NAME docs_snippet_matches_evaluate_example
             COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DPAGE=docs/evaluation.md
                     -DEXAMPLE=docs/examples/evaluate.cpp
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/docs_snippet_test.cmake)
    # The tensors example of docs/tensors.md, on the bundled sample.
    add_test(NAME docs_example_tensors
             COMMAND example_tensors ${CMAKE_CURRENT_SOURCE_DIR}/data/sample
                     ${CMAKE_CURRENT_BINARY_DIR}/docs_example_tensors.h5)
    set_tests_properties(docs_example_tensors PROPERTIES PASS_REGULAR_EXPRESSION
                         "7 images, 28 objects, 28 grasps\n00001 \\(640 x 480\\): 3 objects, image 64 x 64\n  3 pen \\[0.232812, 0.45625, 0.5625, 0.510417\\] relations 0 2 3\n")
    add_test(NAME docs_snippet_matches_tensors_example
             COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DPAGE=docs/tensors.md
                     -DEXAMPLE=docs/examples/tensors.cpp
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/docs_snippet_test.cmake)
    # The annotator's window under a virtual display, driven by xdotool (tests/gui).
    if(VMRD_WITH_GUI)
      add_test(NAME annotator_gui
               COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/gui/annotate_gui_test.sh $<TARGET_FILE:vmrd>
                       ${CMAKE_CURRENT_SOURCE_DIR}/data/sample ${CMAKE_CURRENT_BINARY_DIR}/annotator_gui)
      set_tests_properties(annotator_gui PROPERTIES TIMEOUT 120 RUN_SERIAL TRUE)
    endif()
    # The training tensors read from Python (h5py, numpy): shapes and values (docs/tensors.md).
    add_test(NAME python_tensors
             COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/python/test_tensors.py $<TARGET_FILE:vmrd>
                     ${CMAKE_CURRENT_SOURCE_DIR}/data/sample)
    # COCO as pycocotools reads it: each segmentation's mask (annToMask) is its box's pixels.
    add_test(NAME python_coco_masks
             COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/python/test_coco_masks.py
                     $<TARGET_FILE:vmrd> ${CMAKE_CURRENT_SOURCE_DIR}/data/sample)
  endif()

  # The sources stay readable: no file outside tests over 900 lines, no function over 120.
  add_test(NAME source_sizes COMMAND python3 ${PROJECT_SOURCE_DIR}/scripts/sizes.py)

  # scripts/relation_confusion.py: Rel. as the golden fixture's, and a hand-made case's tables.
  add_test(NAME python_relation_confusion
           COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/python/test_relation_confusion.py
                   ${PROJECT_SOURCE_DIR}/scripts/relation_confusion.py
                   ${CMAKE_CURRENT_SOURCE_DIR}/data/fixtures/eval-golden)
  # scripts/detection_errors.py: Obj. Rec., Obj. Prec. and Img. as the golden fixture's and (with
  # the apps) as vmrd eval's on a hand-made split where every kind of error is counted.
  set(detection_errors_vmrd "")
  if(VMRD_BUILD_APPS)
    set(detection_errors_vmrd $<TARGET_FILE:vmrd>)
  endif()
  add_test(NAME python_detection_errors
           COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/python/test_detection_errors.py
                   ${PROJECT_SOURCE_DIR}/scripts/detection_errors.py
                   ${CMAKE_CURRENT_SOURCE_DIR}/data/fixtures/eval-golden
                   ${detection_errors_vmrd})

  # find_package(vmrd) works for a consumer: install into a temporary prefix and build a tiny
  # project against it; with libtorch, another one against the "net" component.
  add_test(NAME install_consumer
           COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                   -DBINARY_DIR=${PROJECT_BINARY_DIR}
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_consumer
                   -DCONSUMER=consumer
                   -DDATA_DIR=${CMAKE_CURRENT_SOURCE_DIR}/data/sample
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/install/consumer_test.cmake)
  set_tests_properties(install_consumer PROPERTIES TIMEOUT 300)
  add_test(NAME install_consumer_components
           COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                   -DBINARY_DIR=${PROJECT_BINARY_DIR}
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_consumer_components
                   -DCONSUMER=consumer_components
                   -DDATA_DIR=${CMAKE_CURRENT_SOURCE_DIR}/data/sample
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/install/consumer_test.cmake)
  set_tests_properties(install_consumer_components PROPERTIES TIMEOUT 600)
  if(VMRD_WITH_TORCH)
    add_test(NAME install_consumer_net
             COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                     -DBINARY_DIR=${PROJECT_BINARY_DIR}
                     -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_consumer_net
                     -DCONSUMER=consumer_net
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/install/consumer_test.cmake)
    set_tests_properties(install_consumer_net PROPERTIES TIMEOUT 300)
  endif()
endif()

if(VMRD_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(VMRD_FUZZ)
  add_subdirectory(fuzz)
endif()
