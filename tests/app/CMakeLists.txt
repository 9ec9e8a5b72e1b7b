# The app without its window (labels app and core: no GL, no display): App's commands
# driven headless, and the small parts it is made of (commands, undo, flags, presets,
# files). Linked against mien_gui like the real app; nothing here creates a GL context.
file(GLOB APP_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(mien_app_tests ${APP_TEST_SOURCES})
target_include_directories(mien_app_tests PRIVATE ${PROJECT_SOURCE_DIR}/app ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(mien_app_tests PRIVATE mien_gui mien_test_main mien_warnings)
target_compile_definitions(mien_app_tests PRIVATE ${MIEN_TEST_DEFINES})
doctest_discover_tests(mien_app_tests TEST_PREFIX "app: "
  PROPERTIES LABELS "app;core" ENVIRONMENT "MIEN_ASSETS=${MIEN_ASSET_DIR}")
