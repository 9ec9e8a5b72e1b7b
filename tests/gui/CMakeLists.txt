# GUI tests under Xvfb (label gui): the real `mien` window driven by xdotool.
# The script re-runs itself under xvfb-run and exits 77 (skipped) when xvfb-run,
# xdotool or ImageMagick is missing.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME "gui: annotate_mix_save" COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/gui_annotate_mix.py)
  set_tests_properties("gui: annotate_mix_save" PROPERTIES LABELS gui SKIP_RETURN_CODE 77 TIMEOUT 240 RESOURCE_LOCK xvfb
    ENVIRONMENT "MIEN=$<TARGET_FILE:mien>;MIEN_ASSETS=${MIEN_ASSET_DIR};MIEN_SHADERS=${MIEN_SHADER_DIR}")
endif()

# The app's window-free logic (commands, undo, flags, presets, files): plain doctest,
# no display needed. Compiled from the app's sources so it links no GL.
add_executable(mien_gui_logic_tests test_gui_logic.cpp
  ${PROJECT_SOURCE_DIR}/app/gui/commands.cpp ${PROJECT_SOURCE_DIR}/app/gui/app_options.cpp
  ${PROJECT_SOURCE_DIR}/app/gui/presets.cpp ${PROJECT_SOURCE_DIR}/app/gui/documents.cpp
  ${PROJECT_SOURCE_DIR}/app/gui/recent_files.cpp)
target_include_directories(mien_gui_logic_tests PRIVATE ${PROJECT_SOURCE_DIR}/app ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(mien_gui_logic_tests PRIVATE mien_core mien_test_main mien_warnings)
target_compile_definitions(mien_gui_logic_tests PRIVATE ${MIEN_TEST_DEFINES})
doctest_discover_tests(mien_gui_logic_tests TEST_PREFIX "gui-logic: "
  PROPERTIES LABELS "gui" ENVIRONMENT "MIEN_ASSETS=${MIEN_ASSET_DIR}")

add_test(NAME "gui: auto_place" COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/gui_auto_place.sh)
set_tests_properties("gui: auto_place" PROPERTIES LABELS gui SKIP_RETURN_CODE 77 TIMEOUT 240 RESOURCE_LOCK xvfb
  ENVIRONMENT "MIEN=$<TARGET_FILE:mien>;MIEN_ASSETS=${MIEN_ASSET_DIR};MIEN_SHADERS=${MIEN_SHADER_DIR}")
