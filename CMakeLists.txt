cmake_minimum_required(VERSION 3.25)
project(automode_studio VERSION 0.3.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# bit-identical runs in every build (robot-model.md §12): no contraction into FMA
add_compile_options(-Wall -Wextra -ffp-contract=off)
# g++ 12 reports -Wrestrict false positives inside std::string at -O2/-O3 (GCC bug 105329), and
# -Wstringop-overflow ones inside libstdc++'s string and vector copies, whose inlining changes
# with precompiled headers
add_compile_options(-Wno-restrict -Wno-stringop-overflow)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

option(AUTOMODE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(AUTOMODE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(box2d 2.4 REQUIRED CONFIG)
find_package(CLI11 REQUIRED CONFIG)
find_package(nlohmann_json 3.11 REQUIRED CONFIG)
find_package(GTest REQUIRED CONFIG)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(GRAPHVIZ REQUIRED IMPORTED_TARGET libcgraph libgvc)
# the studio; Qt Charts is GPL-3 only, so plots are painted with QPainter (views/)
find_package(Qt6 6.4 REQUIRED COMPONENTS Widgets Gui Svg SvgWidgets Test)

add_subdirectory(core)
add_subdirectory(tasks)
add_subdirectory(simulation)
add_subdirectory(views)
add_subdirectory(headless)
add_subdirectory(app)
# the reduced Study A's U-Human controllers (plug-ins built against core/sdk, into build/u-human/)
add_subdirectory(resources/controllers/study-a-reduced)

enable_testing()
add_subdirectory(tests)
