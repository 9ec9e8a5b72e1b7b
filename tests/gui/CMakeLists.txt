# GUI tests under Xvfb (label gui): the real `mien` window driven by xdotool.
# The script re-runs itself under xvfb-run and exits 77 (skipped) when xvfb-run,
# xdotool or ImageMagick is missing.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME "gui: annotate_mix_save" COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/gui_annotate_mix.py)
  set_tests_properties("gui: annotate_mix_save" PROPERTIES LABELS gui SKIP_RETURN_CODE 77 TIMEOUT 240 RESOURCE_LOCK xvfb
    ENVIRONMENT "MIEN=$<TARGET_FILE:mien>;MIEN_ASSETS=${MIEN_ASSET_DIR};MIEN_SHADERS=${MIEN_SHADER_DIR}")
  # The Teach view: six steps by keyboard for each model kind, each drawn, no label clipped.
  add_test(NAME "gui: teach_steps" COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/gui_teach_steps.py)
  set_tests_properties("gui: teach_steps" PROPERTIES LABELS gui SKIP_RETURN_CODE 77 TIMEOUT 400 RESOURCE_LOCK xvfb
    ENVIRONMENT "MIEN=$<TARGET_FILE:mien>;MIEN_ASSETS=${MIEN_ASSET_DIR};MIEN_SHADERS=${MIEN_SHADER_DIR}")
  add_test(NAME "gui: kill_restore" COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/gui_kill_restore.py)
  set_tests_properties("gui: kill_restore" PROPERTIES LABELS gui SKIP_RETURN_CODE 77 TIMEOUT 240 RESOURCE_LOCK xvfb
    ENVIRONMENT "MIEN=$<TARGET_FILE:mien>;MIEN_ASSETS=${MIEN_ASSET_DIR};MIEN_SHADERS=${MIEN_SHADER_DIR}")
endif()

add_test(NAME "gui: auto_place" COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/gui_auto_place.sh)
set_tests_properties("gui: auto_place" PROPERTIES LABELS gui SKIP_RETURN_CODE 77 TIMEOUT 240 RESOURCE_LOCK xvfb
  ENVIRONMENT "MIEN=$<TARGET_FILE:mien>;MIEN_ASSETS=${MIEN_ASSET_DIR};MIEN_SHADERS=${MIEN_SHADER_DIR}")
