# The reduced Study A's U-Human controllers, one library per task, built with the studio into
# <build>/u-human/ (resources/studies/study-a-reduced.json names them there). Also a stand-alone project.
cmake_minimum_required(VERSION 3.16)
project(UHumanNonExpert LANGUAGES CXX)
find_path(AUTOMODE_SDK_DIR automode/controller.h HINTS "${CMAKE_CURRENT_SOURCE_DIR}/../../../core/sdk" REQUIRED)
foreach(task sca lcn cfa spc aac)
  string(TOUPPER ${task} id)
  add_library(u-human-${task} MODULE UHumanNonExpert.cpp)
  target_include_directories(u-human-${task} PRIVATE ${AUTOMODE_SDK_DIR})
  target_compile_definitions(u-human-${task} PRIVATE AUTOMODE_TASK_${id})
  target_compile_features(u-human-${task} PRIVATE cxx_std_20)
  set_target_properties(u-human-${task} PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/u-human)
endforeach()
