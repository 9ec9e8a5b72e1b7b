cmake_minimum_required(VERSION 3.25)
project(mien VERSION 0.1.0 LANGUAGES C CXX)

# mien: facial expression synthesis by RBF networks and image warping.
# Every dependency is a Debian package; see README.md (quick start) and .ci/run.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(MIEN_BUILD_APP "Build the GL renderer, the desktop app and the mien executable" ON)
option(MIEN_BUILD_TESTS "Build the doctest suites and register CTest tests" ON)
option(MIEN_BUILD_BENCH "Build the Google Benchmark targets" ON)
option(MIEN_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(MIEN_WERROR "Treat warnings as errors" OFF)
option(MIEN_FUZZ "Build the libFuzzer targets (tests/fuzz; needs clang, implies ASan + UBSan)" OFF)

if(MIEN_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

if(MIEN_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "MIEN_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang")
  endif()
  # Everything instrumented for coverage and checked by the sanitizers; only the fuzz
  # targets link libFuzzer's main (tests/fuzz/CMakeLists.txt).
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Warnings for the project's own code only (third-party sources get none).
add_library(mien_warnings INTERFACE)
target_compile_options(mien_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
  -Wno-sign-conversion $<$<BOOL:${MIEN_WERROR}>:-Werror>)

find_package(PkgConfig REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(glm REQUIRED)
find_package(Threads REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
# libjpeg-turbo (Debian libjpeg62-turbo-dev): every JPEG, full and scaled (core/src/jpeg_decoder.h says why not stb_image).
find_package(JPEG REQUIRED)
# libpng (Debian libpng-dev): every PNG read (core/src/png_decoder.h); stb_image_write writes them.
find_package(PNG REQUIRED)

# Where the executables find assets/ and shaders/ when run from the build tree.
# At run time MIEN_ASSETS / MIEN_SHADERS override these.
set(MIEN_ASSET_DIR "${CMAKE_CURRENT_SOURCE_DIR}/assets")
set(MIEN_SHADER_DIR "${CMAKE_CURRENT_SOURCE_DIR}/shaders")
# The real faces (London set, lisa set: CC BY 4.0, see data/*/ATTRIBUTION.md) live in the
# repository; MIEN_SHARED_DATA at run time points the tests at another copy.
set(MIEN_SHARED_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/data")

add_subdirectory(core)
if(MIEN_BUILD_APP)
  add_subdirectory(app)
endif()
if(MIEN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(MIEN_BUILD_BENCH)
  add_subdirectory(bench)
endif()
add_subdirectory(tools)
