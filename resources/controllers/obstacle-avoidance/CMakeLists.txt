cmake_minimum_required(VERSION 3.16)
project(ObstacleAvoidance LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
# this example lives in the studio's tree: the SDK header is two levels up, in core/sdk
find_path(AUTOMODE_SDK_DIR automode/controller.h
  HINTS ENV AUTOMODE_SDK_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../../../core/sdk"
  DOC "directory holding automode/controller.h")
if(NOT AUTOMODE_SDK_DIR)
  message(FATAL_ERROR "automode/controller.h not found: configure with -DAUTOMODE_SDK_DIR=<studio>/core/sdk")
endif()
add_library(ObstacleAvoidance MODULE ObstacleAvoidance.cpp)
target_include_directories(ObstacleAvoidance PRIVATE ${AUTOMODE_SDK_DIR})
target_compile_options(ObstacleAvoidance PRIVATE -Wall -Wextra)
set_target_properties(ObstacleAvoidance PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
