# libFuzzer targets, one per reader of user input (docs/reliability.md). Built by the fuzz preset
# with clang: `cmake --preset fuzz && cmake --build build-fuzz`, then e.g.
#   build-fuzz/bin/task_file_fuzzer fuzz/corpus/task_file -max_total_time=60
file(GLOB FUZZERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_fuzzer.cpp)
foreach(source ${FUZZERS})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE automode_experiments)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endforeach()
