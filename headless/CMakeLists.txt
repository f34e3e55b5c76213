file(GLOB_RECURSE CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
find_package(MPI REQUIRED COMPONENTS CXX)
add_executable(automode ${CLI_SOURCES})
target_link_libraries(automode PRIVATE automode_simulation CLI11::CLI11 nlohmann_json::nlohmann_json PkgConfig::GRAPHVIZ MPI::MPI_CXX)
