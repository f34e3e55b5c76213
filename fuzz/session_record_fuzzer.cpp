// C-Human session records (experiments/records/session_record.h): what the studio resumes and a
// study reads a submitted design from. Properties: the summary is consistent with the lines read.
#include <cmath>

#include "experiments/records/session_record.h"
#include "fuzz/fuzz_input.h"

using namespace automode;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string content = fuzz::as_text(data, size);
  auto record = SessionRecord::parse(content, "fuzz.jsonl");
  if (!record) {
    fuzz::require_bounded_message(record.error().message);
    return 0;
  }
  fuzz::require(record->budget_s > 0, "an accepted record has a positive budget");
  fuzz::require(record->elapsed_s >= 0 && !std::isnan(record->elapsed_s), "elapsed time is a non-negative number");
  fuzz::require(!record->submitted || record->submitted_t <= record->elapsed_s + 1e-9, "nothing follows the submit");
  for (const SessionTest& t : record->tests)
    fuzz::require(t.seeds.size() == t.scores.size(), "a test has one score per seed");
  return 0;
}
