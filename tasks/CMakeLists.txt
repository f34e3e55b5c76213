file(GLOB_RECURSE TASK_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# the task files of resources/tasks are compiled in, so every binary knows the paper's tasks
file(GLOB TASK_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/resources/tasks/*.json)
set(EMBEDDED_TASKS_CPP ${CMAKE_CURRENT_BINARY_DIR}/embedded_tasks.cpp)
add_custom_command(
  OUTPUT ${EMBEDDED_TASKS_CPP}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${EMBEDDED_TASKS_CPP} -DINPUT_DIR=${PROJECT_SOURCE_DIR}/resources/tasks
          -P ${PROJECT_SOURCE_DIR}/cmake/embed_files.cmake
  DEPENDS ${TASK_FILES} ${PROJECT_SOURCE_DIR}/cmake/embed_files.cmake
  COMMENT "Embedding task files")
add_library(automode_tasks STATIC ${TASK_SOURCES} ${EMBEDDED_TASKS_CPP})
target_link_libraries(automode_tasks PUBLIC automode_core PRIVATE nlohmann_json::nlohmann_json)
