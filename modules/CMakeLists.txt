# SystemC: the memory subsystems, the functional units and their variants, and the top-level
# netlist, as one library the program and the tests link.
file(GLOB_RECURSE SIM_SOURCES CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/plumbing/*.cpp ${PROJECT_SOURCE_DIR}/memories/*.cpp ${PROJECT_SOURCE_DIR}/modules/*.cpp ${PROJECT_SOURCE_DIR}/top/sim/*.cpp)
add_library(scalempa_sim STATIC ${SIM_SOURCES})
target_link_libraries(scalempa_sim PUBLIC scalempa_models PkgConfig::SYSTEMC)
