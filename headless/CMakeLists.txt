file(GLOB_RECURSE CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER CLI_SOURCES EXCLUDE REGEX "/controller_host/|/drawing/")
# drawing/: the plots through the studio's painters (Qt) and `fsm svg` through Graphviz, each with
# a stand-in that says what is missing, so the engine build (docs/cluster.md) has the same commands
set(DRAWING ${CMAKE_CURRENT_SOURCE_DIR}/drawing)
if(TARGET automode_views)
  list(APPEND CLI_SOURCES ${DRAWING}/qt_report_drawing.cpp ${DRAWING}/offscreen_qt.cpp)
else()
  list(APPEND CLI_SOURCES ${DRAWING}/no_report_drawing.cpp)
endif()
if(TARGET PkgConfig::GRAPHVIZ)
  list(APPEND CLI_SOURCES ${DRAWING}/graphviz_render.cpp)
else()
  list(APPEND CLI_SOURCES ${DRAWING}/no_graphviz_render.cpp)
endif()
find_package(MPI REQUIRED COMPONENTS CXX)
# resources/bench (the --mix sample and its provenance, the --scores suite) are compiled in
file(GLOB BENCH_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/resources/bench/*)
set(EMBEDDED_BENCH_CPP ${CMAKE_CURRENT_BINARY_DIR}/embedded_bench_files.cpp)
add_custom_command(
  OUTPUT ${EMBEDDED_BENCH_CPP}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${EMBEDDED_BENCH_CPP} -DINPUT_DIR=${PROJECT_SOURCE_DIR}/resources/bench
          -DPATTERN=* -DFUNCTION=embedded_bench_files -DHEADER=headless/commands/bench_resources.h
          -P ${PROJECT_SOURCE_DIR}/cmake/embed_files.cmake
  DEPENDS ${BENCH_FILES} ${PROJECT_SOURCE_DIR}/cmake/embed_files.cmake
  COMMENT "Embedding bench files")
add_executable(automode ${CLI_SOURCES} ${EMBEDDED_BENCH_CPP})
target_link_libraries(automode PRIVATE automode_experiments CLI11::CLI11 nlohmann_json::nlohmann_json MPI::MPI_CXX)
# automode_views: the study report's painters (study analyze renders them offscreen)
if(TARGET automode_views)
  target_link_libraries(automode PRIVATE automode_views)
endif()
if(TARGET PkgConfig::GRAPHVIZ)
  target_link_libraries(automode PRIVATE PkgConfig::GRAPHVIZ)
endif()
# where `automode controller new` finds the in-tree SDK header for the skeleton's CMakeLists.txt
target_compile_definitions(automode PRIVATE AUTOMODE_SDK_SOURCE_DIR="${PROJECT_SOURCE_DIR}/core/sdk"
  AUTOMODE_SDK_INSTALL_DIR="${CMAKE_INSTALL_PREFIX}/include")

# one process per run that loads a U-Human controller library (simulation/controller_process.h)
add_executable(automode-controller-host controller_host/controller_host.cpp)
target_link_libraries(automode-controller-host PRIVATE automode_core ${CMAKE_DL_LIBS})
add_dependencies(automode automode-controller-host)

# `cmake --install build [--prefix P]`: the CLI, the host beside it, and the SDK header for
# controller projects (the skeleton's CMakeLists.txt looks in <prefix>/include)
install(TARGETS automode automode-controller-host RUNTIME DESTINATION bin)
install(FILES ${PROJECT_SOURCE_DIR}/core/sdk/automode/controller.h DESTINATION include/automode)
