include(GoogleTest)

# one test binary per layer; test files mirror the sources (core/fsm/x.cpp ↔ tests/core/fsm/x_test.cpp)
function(automode_test_binary name dir)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*_test.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(${name} ${sources})
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest_main GTest::gmock)
  target_compile_definitions(${name} PRIVATE
    AUTOMODE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    AUTOMODE_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${dir})
endfunction()

automode_test_binary(core_tests core automode_core)
automode_test_binary(tasks_tests tasks automode_tasks)
automode_test_binary(simulation_tests simulation automode_simulation)
automode_test_binary(headless_tests headless nlohmann_json::nlohmann_json)
if(TARGET headless_tests)
  add_dependencies(headless_tests automode)
endif()
