// A study's runs.csv, through both of its readers (the runner's resume and the analysis).
#include "core/protocol/study_analysis.h"
#include "core/protocol/study_record.h"
#include "fuzz/fuzz_input.h"

using namespace automode;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text = fuzz::as_text(data, size);
  auto records = parse_runs_csv(text, "runs.csv");
  if (!records) fuzz::require_bounded_message(records.error().message);
  std::vector<std::string> warnings;
  auto runs = parse_study_runs(text, "runs.csv", &warnings);
  if (!runs) {
    fuzz::require_bounded_message(runs.error().message);
  } else if (!runs->empty()) {
    (void)analyze_study(std::move(*runs));  // the statistics take whatever the reader accepts
  }
  return 0;
}
