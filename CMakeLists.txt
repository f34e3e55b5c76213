cmake_minimum_required(VERSION 3.25)
project(automode_studio VERSION 0.3.1 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# bit-identical runs in every build (robot-model.md §12): no contraction into FMA
add_compile_options(-Wall -Wextra -ffp-contract=off)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  # g++ 12 reports -Wrestrict false positives inside std::string at -O2/-O3 (GCC bug 105329), and
  # -Wstringop-overflow ones inside libstdc++'s string and vector copies, whose inlining changes
  # with precompiled headers
  add_compile_options(-Wno-restrict -Wno-stringop-overflow)
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

# libFuzzer targets of every reader (fuzz/, docs/reliability.md): clang, the engine only
option(AUTOMODE_FUZZ "Build the readers' libFuzzer targets (clang) instead of the tools" OFF)
if(AUTOMODE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "AUTOMODE_FUZZ needs clang (libFuzzer): cmake --preset fuzz")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
option(AUTOMODE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(AUTOMODE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# The studio (Qt 6: automode-studio, the painters, the CLI's plots) is on unless Qt is disabled:
# `cmake --preset engine` builds the engine and the automode CLI alone, for a cluster node
# without Qt (docs/cluster.md).
if(CMAKE_DISABLE_FIND_PACKAGE_Qt6 OR AUTOMODE_FUZZ)
  set(studio_default OFF)
else()
  set(studio_default ON)
endif()
option(AUTOMODE_STUDIO "Build the studio (Qt 6): automode-studio, the painters and the CLI's plots" ${studio_default})

find_package(box2d 2.4 REQUIRED CONFIG)
find_package(CLI11 REQUIRED CONFIG)
find_package(nlohmann_json 3.11 REQUIRED CONFIG)
find_package(Threads REQUIRED)
# the tests need GoogleTest; a node without it builds the tools alone
find_package(GTest CONFIG)
# Graphviz lays out the editor's graphs and `fsm svg`; the engine build does without it
find_package(PkgConfig)
if(PkgConfig_FOUND)
  pkg_check_modules(GRAPHVIZ IMPORTED_TARGET libcgraph libgvc)
endif()
if(AUTOMODE_STUDIO)
  if(NOT TARGET PkgConfig::GRAPHVIZ)
    message(FATAL_ERROR "the studio needs Graphviz (libgraphviz-dev and pkg-config); -DAUTOMODE_STUDIO=OFF builds the engine alone")
  endif()
  # Qt Charts is GPL-3 only, so plots are painted with QPainter (views/)
  find_package(Qt6 6.4 REQUIRED COMPONENTS Widgets Gui Svg SvgWidgets Test)
endif()

add_subdirectory(core)
add_subdirectory(tasks)
add_subdirectory(simulation)
add_subdirectory(experiments)
if(AUTOMODE_FUZZ)
  add_subdirectory(fuzz)
  return()
endif()
if(AUTOMODE_STUDIO)
  add_subdirectory(views)
endif()
add_subdirectory(headless)
if(AUTOMODE_STUDIO)
  add_subdirectory(app)
endif()
# the reduced Study A's U-Human controllers (plug-ins built against core/sdk, into build/u-human/)
add_subdirectory(resources/controllers/study-a-reduced)

if(GTest_FOUND)
  enable_testing()
  add_subdirectory(tests)
else()
  message(STATUS "GoogleTest not found: the tools are built, the tests are not")
endif()
message(STATUS "AutoMoDe Studio ${PROJECT_VERSION}: studio ${AUTOMODE_STUDIO}, Graphviz ${GRAPHVIZ_FOUND}, tests ${GTest_FOUND}")
