# Test suites. Labels say what a test needs:
#   core  pure C++ (no GL, no display)     gl   an OSMesa context (no display)
#   cli   the mien executable end to end   gui  Xvfb + xdotool
#   observer  tools/observer's recognisers judging mien's faces (Node; skipped without it)
#   app   the app's commands, headless (also labelled core: no GL, no display)
# The real faces (data/london, data/lisa) are in the repository, so the tests that read
# them always run; a missing data/ is a failure, not a skip (MIEN_SHARED_DATA points
# them elsewhere). "SKIPPED: <reason>" is kept for what a machine may lack (GL, dlib,
# Xvfb, ffmpeg, Node).
find_package(doctest REQUIRED)
include(doctest)

set(MIEN_TEST_DEFINES
  MIEN_TEST_SHARED_DATA="${MIEN_SHARED_DATA_DIR}"
  MIEN_TEST_ASSETS="${MIEN_ASSET_DIR}"
  MIEN_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_library(mien_test_main STATIC test_main.cpp)
target_link_libraries(mien_test_main PUBLIC doctest::doctest)

# doctest_discover_tests reads the case names as a CMake list, so a name with ';' is cut
# there and its ctest entry selects no case at all and passes: 31 cases ran under ctest
# that way without running (one had failed unseen). Refuse such names here.
file(GLOB_RECURSE ALL_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(source ${ALL_TEST_SOURCES})
  file(STRINGS ${source} semicolon_cases REGEX "TEST_CASE\\(\"[^\"]*;")
  if(semicolon_cases)
    message(FATAL_ERROR "${source}: a TEST_CASE name contains ';', which doctest_discover_tests cuts "
                        "(ctest would run nothing for it); use ',' instead")
  endif()
endforeach()

file(GLOB CORE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/*.cpp)
add_executable(mien_core_tests ${CORE_TEST_SOURCES})
target_include_directories(mien_core_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mien_core_tests PRIVATE mien_core mien_test_main mien_warnings JPEG::JPEG PNG::PNG)  # test_jpeg_decoder and test_png_decoder encode their own files
target_compile_definitions(mien_core_tests PRIVATE ${MIEN_TEST_DEFINES})
doctest_discover_tests(mien_core_tests TEST_PREFIX "core: "
  PROPERTIES LABELS core SKIP_REGULAR_EXPRESSION "SKIPPED:"
  ENVIRONMENT "MIEN_ASSETS=${MIEN_ASSET_DIR}")

add_subdirectory(fuzz)

if(MIEN_BUILD_APP)
  file(GLOB GL_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gl/*.cpp)
  if(GL_TEST_SOURCES)
    add_executable(mien_gl_tests ${GL_TEST_SOURCES})
    target_include_directories(mien_gl_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(mien_gl_tests PRIVATE mien_gl mien_core mien_test_main mien_warnings)
    target_compile_definitions(mien_gl_tests PRIVATE ${MIEN_TEST_DEFINES})
    doctest_discover_tests(mien_gl_tests TEST_PREFIX "gl: "
      PROPERTIES LABELS gl SKIP_REGULAR_EXPRESSION "SKIPPED:"
      ENVIRONMENT "MIEN_ASSETS=${MIEN_ASSET_DIR};MIEN_SHADERS=${MIEN_SHADER_DIR}")
  endif()
  add_subdirectory(app)
  add_subdirectory(cli)
  add_subdirectory(observer)
  add_subdirectory(gui)
endif()
