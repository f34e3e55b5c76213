#pragma once
/// The reference of `automode fidelity`: a CSV of task, fsm, seed, score from another simulator or
/// from robots, or of task, id, seed, score with the FSMs in a list of id, fsm (as the ARGoS
/// reference set ships them). Every error names the file, the line and the token (UsageError).
#include <string>
#include <vector>

#include "simulation/design.h"
#include "tasks/task_definition.h"

namespace automode::cli {

struct ReferenceInput {
  std::string reference;                ///< the CSV of scores
  std::string fsm_list;                 ///< id,fsm (more columns allowed); needed for an id column without fsm
  std::vector<std::string> task_files;  ///< ID=PATH: the reference's task ID runs on this task file (or built-in id)
  std::vector<std::string> only_tasks;  ///< keep these reference tasks only (case-insensitive); empty: all
};

struct ReferenceTask {
  std::string name;    ///< as the reference first spells it
  std::string source;  ///< the built-in id or the task file it runs on here
  TaskDefinition definition;
};

struct ReferencePair {
  size_t task = 0;     ///< index into ReferenceSet::tasks
  std::string id;      ///< the id column, or F1, F2, … in order of first appearance
  std::string fsm;     ///< canonical FSM string
  Design design;
  std::vector<double> scores;  ///< in the file's order
};

struct ReferenceSet {
  std::vector<ReferenceTask> tasks;  ///< in order of first appearance
  std::vector<ReferencePair> pairs;  ///< in order of first appearance
};

/// Reads and checks everything before any run: columns, tasks, FSMs, seeds (integers, no
/// duplicate per pair) and scores (finite numbers).
ReferenceSet read_reference(const ReferenceInput& input);

}  // namespace automode::cli
