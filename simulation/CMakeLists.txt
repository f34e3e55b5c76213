file(GLOB_RECURSE SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(automode_simulation STATIC ${SIM_SOURCES})
target_link_libraries(automode_simulation PUBLIC automode_tasks PRIVATE box2d::box2d nlohmann_json::nlohmann_json)
