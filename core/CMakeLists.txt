# mien_core: everything that is not drawing. Links no GL and no GUI library, so a stray
# GL or ImGui include here fails to build instead of slipping through.
file(GLOB MIEN_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(mien_core STATIC ${MIEN_CORE_SOURCES})
target_include_directories(mien_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mien_core
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json glm::glm
  PRIVATE PkgConfig::STB JPEG::JPEG PNG::PNG Threads::Threads mien_warnings)
target_compile_definitions(mien_core PRIVATE
  MIEN_DEFAULT_ASSET_DIR="${MIEN_ASSET_DIR}"
  MIEN_DEFAULT_DATA_DIR="${MIEN_SHARED_DATA_DIR}"
  MIEN_VERSION_STRING="${PROJECT_VERSION}")
# GLM: radians everywhere, no deprecated degree APIs.
target_compile_definitions(mien_core PUBLIC GLM_FORCE_RADIANS)
