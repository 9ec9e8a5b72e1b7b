# CLI end-to-end tests (label cli): each case of cli_cases.sh is one CTest test running
# the real `mien` executable on the bundled assets.
add_executable(mien_test_imgdiff imgdiff.cpp)
target_link_libraries(mien_test_imgdiff PRIVATE mien_core)
target_include_directories(mien_test_imgdiff PRIVATE ${PROJECT_SOURCE_DIR}/tests)  # image_compare.h

set(MIEN_CLI_CASES help usage_errors neutral_is_exact happy_moves_mouth gl_matches_cpu gl_errors bad_input
    warp_repeat convert_round_trip train_models train_progress detect_bundled sheet_and_eval teach_steps outputs_never_hurt_inputs
    hostile_files auto_place batch_many batch_folder animate json_output smooth_warp expression_texture)
foreach(case IN LISTS MIEN_CLI_CASES)
  add_test(NAME "cli: ${case}" COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_cases.sh ${case})
  set_tests_properties("cli: ${case}" PROPERTIES LABELS cli SKIP_RETURN_CODE 77 TIMEOUT 300
    ENVIRONMENT "MIEN=$<TARGET_FILE:mien>;IMGDIFF=$<TARGET_FILE:mien_test_imgdiff>;MIEN_ASSETS=${MIEN_ASSET_DIR};MIEN_SHADERS=${MIEN_SHADER_DIR};SHARED_DATA=${MIEN_SHARED_DATA_DIR};MIEN_SOURCE=${PROJECT_SOURCE_DIR}")
endforeach()
