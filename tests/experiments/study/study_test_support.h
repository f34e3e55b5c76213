#pragma once
// A tiny study on the smoke task for the study loader and runner tests: Vanilla and Chocolate
// at their minimum budgets and a C-Human design from an .fsm file, 2 runs.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "core/fsm/reference_fsms.h"

namespace automode::testing {

inline std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

inline void spit(const std::string& path, const std::string& content) {
  std::filesystem::create_directories(std::filesystem::path(path).parent_path());
  std::ofstream(path, std::ios::binary) << content;
}

/// A fresh directory under the test temp dir, of this process alone: ctest runs the tests of one
/// suite as parallel processes, each setting up the suite's shared directory.
inline std::string fresh_dir(const std::string& name) {
  const std::string d = ::testing::TempDir() + "study_" + name + "_" + std::to_string(::getpid());
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

inline nlohmann::json tiny_study() {
  return nlohmann::json::parse(R"({
    "format": "automode-studio-study/1",
    "name": "tiny",
    "seed": 77,
    "tasks": ["smoke"],
    "methods": [
      {"name": "Vanilla", "kind": "vanilla", "budget": 12},
      {"name": "Chocolate", "kind": "chocolate", "budget": 900},
      {"name": "C-Human", "kind": "c-human", "designer": "tester", "designs": {"smoke": "designs/c-human-smoke.fsm"}}
    ],
    "assessment": {"runs": 2, "environments": ["simulation"]}
  })");
}

/// Writes the study (and its C-Human design) into `dir`; returns the study file's path.
inline std::string write_study(const std::string& dir, const nlohmann::json& study, bool with_design = true) {
  const std::string path = dir + "/tiny.json";
  spit(path, study.dump(2));
  if (with_design)
    spit(dir + "/designs/c-human-smoke.fsm", nlohmann::json{{"format", "automode-studio-fsm/1"}, {"fsm", std::string(kF4Fsm)}}.dump());
  return path;
}

}  // namespace automode::testing
