find_package(Boost 1.74 REQUIRED)
file(GLOB_RECURSE CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# the version lives in one generated file (core/version.h), so a bump recompiles it alone
configure_file(version.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/version.cpp @ONLY)
add_library(automode_core STATIC ${CORE_SOURCES} ${CMAKE_CURRENT_BINARY_DIR}/version.cpp)
target_include_directories(automode_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(automode_core PUBLIC Threads::Threads)
target_link_libraries(automode_core PRIVATE Boost::headers)
target_link_libraries(automode_core PRIVATE nlohmann_json::nlohmann_json)
