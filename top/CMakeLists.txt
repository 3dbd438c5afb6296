# The command-line program: a thin layer over the libraries, so tests link those directly.
file(GLOB CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/report/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/sweep/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/evaluate/*.cpp)
add_library(scalempa_cli STATIC ${CLI_SOURCES})
# `scalempa --version` prints the project version (the top CMakeLists.txt), on this file alone so
# that a version bump recompiles one file.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/cli/command_options.cpp PROPERTIES
  COMPILE_DEFINITIONS "SCALEMPA_VERSION=\"${PROJECT_VERSION}\"")
target_link_libraries(scalempa_cli PUBLIC scalempa_models scalempa_sim)
# SQLite's C library writes `--ompl-db` (report/ompl_db.cpp). Debian's libsqlite3-dev ships a
# pkg-config file, not a CMake package (as SystemC, in the top CMakeLists.txt); GLOBAL, so that
# tests/ can link it too.
pkg_check_modules(SQLITE3 REQUIRED IMPORTED_TARGET GLOBAL sqlite3)
target_link_libraries(scalempa_cli PRIVATE PkgConfig::SQLITE3)

add_executable(scalempa main.cpp)
target_link_libraries(scalempa PRIVATE scalempa_cli)
set_target_properties(scalempa PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
