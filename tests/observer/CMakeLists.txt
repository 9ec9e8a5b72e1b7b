# The automated observer (tools/observer) end to end, on a few London subjects. Needs
# Node and `npm ci --prefix tools/observer`; without them the test is skipped (77).
# Not in the default landing set (label observer): run it with  ctest -L observer.
add_test(NAME "observer: london_subjects"
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/observer_test.sh)
set_tests_properties("observer: london_subjects" PROPERTIES LABELS observer SKIP_RETURN_CODE 77 TIMEOUT 600
  ENVIRONMENT "MIEN=$<TARGET_FILE:mien>;MIEN_SOURCE_DIR=${PROJECT_SOURCE_DIR};OBSERVER_WORK=${CMAKE_CURRENT_BINARY_DIR}/observer_work")
