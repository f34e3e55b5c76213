#pragma once
/// DIR/study.json: what identifies a study's output directory — the study file as read, the
/// texts of its tasks, the human and reused designs it was started with, and the pseudo-reality
/// profile. A resume runs from this alone, and a directory holding a different study is refused.
#include <map>
#include <string>
#include <vector>

#include "experiments/study/study_record.h"
#include "core/util/expected.h"

namespace automode {

inline constexpr const char* kStudySnapshotFormat = "automode-studio-study-run/1";

struct StudySnapshot {
  std::string source;      ///< the study file the run started from (informative)
  std::string base_dir;    ///< absolute directory the study's relative paths resolve against
  std::string study_text;  ///< the study file's JSON
  std::map<std::string, std::string> task_texts;  ///< task key → the task's JSON
  std::vector<DesignRow> fixed_designs;  ///< designs not made by the run: human files, reused rows
  std::string pseudo_reality_profile;    ///< the profile's JSON; empty without pseudo-reality
  std::string version;                   ///< the studio version that started the study
};

std::string snapshot_json(const StudySnapshot& snapshot);
Expected<StudySnapshot> parse_snapshot(const std::string& text, const std::string& source);

/// Empty when both describe the same study (JSON compared by value, paths and version ignored),
/// otherwise the first difference, e.g. "the study file differs at seed (2015, not 2016)".
std::string snapshot_difference(const StudySnapshot& stored, const StudySnapshot& now);

}  // namespace automode
