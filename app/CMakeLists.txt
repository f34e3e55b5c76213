# The automode-studio application: everything but main.cpp is a library the gui_ tests link.
file(GLOB_RECURSE APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
list(REMOVE_ITEM APP_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
if(NOT APP_SOURCES)  # nothing but main.cpp yet
  return()
endif()
add_library(automode_app STATIC ${APP_SOURCES})
set_target_properties(automode_app PROPERTIES AUTOMOC ON)
target_link_libraries(automode_app PUBLIC automode_views PRIVATE nlohmann_json::nlohmann_json)
target_precompile_headers(automode_app PRIVATE <QtWidgets> <QtGui> <string> <vector>)
# the Controller dock configures a project with this studio's SDK header when the project has no other
target_compile_definitions(automode_app PRIVATE AUTOMODE_SDK_SOURCE_DIR="${PROJECT_SOURCE_DIR}/core/sdk"
                           AUTOMODE_DOCS_DIR="${PROJECT_SOURCE_DIR}/docs")
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
  add_executable(automode-studio main.cpp)
  target_link_libraries(automode-studio PRIVATE automode_app)
  install(TARGETS automode-studio RUNTIME DESTINATION bin)
endif()
