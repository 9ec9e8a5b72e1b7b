# The drawing side of mien: the GL renderer (shared by the window and OSMesa), the
# CLI commands, the desktop app, and the one `mien` executable that dispatches to them.

find_package(OpenGL REQUIRED)   # headers only; functions come through glad
pkg_check_modules(GLFW REQUIRED IMPORTED_TARGET glfw3)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
find_program(GLAD_EXECUTABLE glad REQUIRED)   # Debian: python3-glad (glad 2)

# --- glad 2 loader, generated at build time from the spec shipped with python3-glad ---
set(GLAD_OUT ${CMAKE_CURRENT_BINARY_DIR}/glad)
add_custom_command(
  OUTPUT ${GLAD_OUT}/src/gl.c ${GLAD_OUT}/include/glad/gl.h
  COMMAND ${GLAD_EXECUTABLE} --quiet --reproducible --api gl:core=3.3 --extensions ""
          --out-path ${GLAD_OUT} c
  COMMENT "Generating the OpenGL 3.3 core loader with glad 2"
  VERBATIM)
add_library(mien_glad STATIC ${GLAD_OUT}/src/gl.c)
target_include_directories(mien_glad SYSTEM PUBLIC ${GLAD_OUT}/include)
set_target_properties(mien_glad PROPERTIES POSITION_INDEPENDENT_CODE ON)

# --- shaders embedded at build time (still loaded from shaders/ when present, so a
# compile error names the file and can be fixed without rebuilding) ---
file(GLOB MIEN_SHADER_FILES CONFIGURE_DEPENDS ${MIEN_SHADER_DIR}/*.vert ${MIEN_SHADER_DIR}/*.frag)
set(EMBED_CPP ${CMAKE_CURRENT_BINARY_DIR}/embedded_shaders.cpp)
add_custom_command(
  OUTPUT ${EMBED_CPP}
  COMMAND ${CMAKE_COMMAND} -DOUT=${EMBED_CPP} -DSHADER_DIR=${MIEN_SHADER_DIR}
          -P ${PROJECT_SOURCE_DIR}/cmake/EmbedShaders.cmake
  DEPENDS ${MIEN_SHADER_FILES} ${PROJECT_SOURCE_DIR}/cmake/EmbedShaders.cmake
  COMMENT "Embedding shaders")

# --- mien_gl: renderer + contexts. Public headers speak core types only. ---
file(GLOB MIEN_GL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gl/*.cpp)
add_library(mien_gl STATIC ${MIEN_GL_SOURCES} ${EMBED_CPP})
target_include_directories(mien_gl PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mien_gl PUBLIC mien_core PRIVATE mien_glad PkgConfig::OSMESA mien_warnings ${CMAKE_DL_LIBS})
target_compile_definitions(mien_gl PRIVATE MIEN_DEFAULT_SHADER_DIR="${MIEN_SHADER_DIR}")

# --- mien_detect: automatic landmarks through dlib where it is installed (optional) ---
find_package(dlib QUIET)
if(dlib_FOUND)
  add_library(mien_detect STATIC detect/landmark_detector_dlib.cpp detect/face_placement.cpp)
  target_link_libraries(mien_detect PUBLIC mien_core PRIVATE dlib::dlib)
  message(STATUS "dlib found: automatic landmarks enabled")
else()
  add_library(mien_detect STATIC detect/landmark_detector_none.cpp detect/face_placement.cpp)
  target_link_libraries(mien_detect PUBLIC mien_core)
  message(STATUS "dlib not found: automatic landmarks disabled")
endif()
target_include_directories(mien_detect PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mien_detect PRIVATE mien_warnings)

# --- mien_cli: the headless commands (synth, warp, train, convert, eval, ...) ---
file(GLOB MIEN_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_library(mien_cli STATIC ${MIEN_CLI_SOURCES})
target_include_directories(mien_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mien_cli PUBLIC mien_core mien_gl mien_detect PRIVATE mien_warnings)

# --- mien_gui: the GLFW + Dear ImGui desktop app. Debian's libimgui-dev ships the
# backends as sources; they are compiled here, without our warning flags. ---
set(IMGUI_BACKENDS /usr/share/doc/libimgui-dev/examples/backends)
add_library(mien_imgui_backends STATIC
  ${IMGUI_BACKENDS}/imgui_impl_glfw.cpp ${IMGUI_BACKENDS}/imgui_impl_opengl3.cpp)
target_include_directories(mien_imgui_backends SYSTEM PUBLIC ${IMGUI_BACKENDS} /usr/include/imgui/backends)
target_link_libraries(mien_imgui_backends PUBLIC PkgConfig::IMGUI PkgConfig::GLFW mien_glad ${CMAKE_DL_LIBS})
target_compile_definitions(mien_imgui_backends PRIVATE IMGUI_IMPL_OPENGL_LOADER_CUSTOM)
# With LOADER_CUSTOM the backend declares no GL functions itself: glad's header does.
target_compile_options(mien_imgui_backends PRIVATE -include glad/gl.h)

file(GLOB MIEN_GUI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gui/*.cpp)
add_library(mien_gui STATIC ${MIEN_GUI_SOURCES})
target_include_directories(mien_gui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# The app links what it uses (the core, the GL renderer, landmark detection for
# Auto-place), never the CLI: what both need lives in the core.
# (ImGui is public: the panels' headers hold ImGui types.)
target_link_libraries(mien_gui PUBLIC mien_core mien_gl mien_detect PkgConfig::IMGUI
  PRIVATE mien_imgui_backends mien_glad PkgConfig::GLFW mien_warnings)

# `mien teach` renders the app's Teach page headless: the one CLI command that uses the GUI
# library (the GUI never uses the CLI).
target_link_libraries(mien_cli PRIVATE mien_gui)

add_executable(mien main.cpp)
target_link_libraries(mien PRIVATE mien_cli mien_gui mien_warnings)
set_target_properties(mien PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
