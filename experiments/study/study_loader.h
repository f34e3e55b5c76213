#pragma once
/// A study made ready to run: the file parsed and checked (spec §2 checks 1–3, 5), its tasks
/// loaded and validated (check 4: tasks of conformance "paper-4.1.1" pass the task validator),
/// its human designs read from their files, the designs it reuses read from the other study's
/// output directory, and its pseudo-reality profile. Everything a run depends on is frozen in
/// the snapshot (DIR/study.json), from which a resume reloads it without the original files.
#include <optional>
#include <string>
#include <vector>

#include "experiments/study/study.h"
#include "experiments/study/study_checks.h"
#include "experiments/study/study_snapshot.h"
#include "simulation/pseudo_reality.h"
#include "tasks/task_definition.h"

namespace automode {

struct LoadedTask {
  std::string key;
  std::string text;  ///< the task's JSON
  TaskDefinition definition;
};

struct LoadedStudy {
  Study study;
  StudySnapshot snapshot;
  std::vector<LoadedTask> tasks;  ///< in study order
  PseudoRealityProfile profile;   ///< used when "pseudo-reality" is an environment
  /// the reused automatic designs' ledgers (for check 6), by "method on task"
  std::vector<std::pair<std::string, std::string>> reused_ledgers;
  std::vector<StudyIssue> warnings;

  const LoadedTask& task(const std::string& key) const;
};

/// The outcome of loading a study file: the study when nothing is an error, and every issue
/// found (errors and warnings, in the order found).
struct StudyLoad {
  std::optional<LoadedStudy> study;
  std::vector<StudyIssue> issues;
  std::string source;
  bool ok() const { return study.has_value(); }
  /// the first error as "<source>: <place>: <message>"
  std::string first_error() const;
};

/// Loads and checks a study file: its tasks, human design files and U-Human controller libraries
/// (each loaded once in a controller host), and reused designs.
StudyLoad load_study(const std::string& path);

/// Reloads the study of an output directory from DIR/study.json alone.
Expected<LoadedStudy> load_study_snapshot(const std::string& dir);

}  // namespace automode
