file(GLOB_RECURSE SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(automode_simulation STATIC ${SIM_SOURCES})
target_link_libraries(automode_simulation PUBLIC automode_tasks PRIVATE box2d::box2d nlohmann_json::nlohmann_json)
# the controller host's place in the build tree, for test binaries that do not sit beside it
target_compile_definitions(automode_simulation PRIVATE
  AUTOMODE_CONTROLLER_HOST_BUILD="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/automode-controller-host")
