#pragma once
/// The files of a new U-Human controller project (design-methods.md §10): a CMake project whose
/// one class compiles, runs and leaves the robot motionless, with commented examples of reading
/// every RM1 variable, and run.sh, which builds it, scores it and shows it in the studio.
#include <map>
#include <string>

namespace automode::cli {

struct SkeletonSettings {
  std::string name;         ///< C++ class and library name: [A-Za-z][A-Za-z0-9_]*
  std::string task = "aac";  ///< the task run.sh runs by default
  std::string sdk_dirs;     ///< CMake list of directories to search for automode/controller.h
  std::string automode;     ///< absolute path of the automode CLI
  std::string studio;       ///< absolute path of automode-studio
  std::string host;         ///< absolute path of automode-controller-host
};

/// Empty when `name` is a valid controller name, else what is wrong with it.
std::string check_controller_name(const std::string& name);

/// File name (relative to the project directory) → content.
std::map<std::string, std::string> controller_skeleton(const SkeletonSettings& settings);

}  // namespace automode::cli
