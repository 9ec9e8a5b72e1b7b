# Fuzzing: every parser a user's file reaches (fuzz_parsers.h).
#  - Always built: mien_fuzz_replay, and a `core` test that replays every input that
#    ever crashed mien (crashes/<parser>/) and the seed corpora (corpus/<parser>/).
#  - With -DMIEN_FUZZ=ON (clang): one libFuzzer target per parser, fuzz_<parser>.
#    See tests/fuzz/README.md for running them.
set(MIEN_FUZZ_PARSERS annotation_json annotation_pts annotation_tem training_set model_rbn1 model_rbn2
    model_additive triangles png jpeg schema)

add_library(mien_fuzz_parsers STATIC fuzz_parsers.cpp)
target_link_libraries(mien_fuzz_parsers PUBLIC mien_core PRIVATE PkgConfig::STB mien_warnings)

add_executable(mien_fuzz_replay fuzz_replay.cpp)
target_link_libraries(mien_fuzz_replay PRIVATE mien_fuzz_parsers mien_warnings)
add_test(NAME "core: fuzz crash inputs and seed corpora replay without a crash"
         COMMAND mien_fuzz_replay ${CMAKE_CURRENT_SOURCE_DIR}/crashes ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
set_tests_properties("core: fuzz crash inputs and seed corpora replay without a crash" PROPERTIES
  LABELS core TIMEOUT 120 ENVIRONMENT "MIEN_ASSETS=${MIEN_ASSET_DIR}")

if(MIEN_FUZZ)
  foreach(parser IN LISTS MIEN_FUZZ_PARSERS)
    add_executable(fuzz_${parser} fuzz_target.cpp)
    target_compile_definitions(fuzz_${parser} PRIVATE MIEN_FUZZ_PARSER="${parser}")
    target_link_libraries(fuzz_${parser} PRIVATE mien_fuzz_parsers)
    target_link_options(fuzz_${parser} PRIVATE -fsanitize=fuzzer)
  endforeach()
  add_custom_target(mien_fuzz_targets)
  list(TRANSFORM MIEN_FUZZ_PARSERS PREPEND fuzz_ OUTPUT_VARIABLE fuzz_target_names)
  add_dependencies(mien_fuzz_targets ${fuzz_target_names})
endif()
