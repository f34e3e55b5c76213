// A study's runs.csv through its one reader (the runner's resume and the analysis), then the
// analysis. Property: what the reader accepted is written back by the writer's row format and
// reads back to the same runs.
#include <cmath>
#include <cstdlib>

#include "experiments/analysis/study_analysis.h"
#include "experiments/study/runs_csv.h"
#include "fuzz/fuzz_input.h"

using namespace automode;

namespace {
bool same(double a, double b) { return (std::isnan(a) && std::isnan(b)) || a == b; }
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text = fuzz::as_text(data, size);
  auto csv = parse_runs_csv(text, "runs.csv");
  if (!csv) {
    fuzz::require_bounded_message(csv.error().message);
    return 0;
  }
  if (csv->complete_bytes > text.size()) std::abort();
  std::string again = std::string(kRunsHeader) + "\n";
  for (const RunRecord& r : csv->runs) again += format_run_row(r) + "\n";
  auto back = parse_runs_csv(again, "again.csv");
  if (!back || !back->canonical_header || back->torn || back->runs.size() != csv->runs.size()) std::abort();
  for (size_t i = 0; i < csv->runs.size(); ++i) {
    const RunRecord& a = csv->runs[i];
    const RunRecord& b = back->runs[i];
    if (a.order != b.order || a.task != b.task || a.environment != b.environment || a.method != b.method ||
        a.run_index != b.run_index || a.seed != b.seed || !same(a.score, b.score) || !same(a.cost, b.cost) ||
        a.flags != b.flags || a.design_hash != b.design_hash || a.version != b.version)
      std::abort();
  }
  std::vector<std::string> warnings;
  auto runs = parse_study_runs(text, "runs.csv", &warnings);
  if (!runs) {
    fuzz::require_bounded_message(runs.error().message);
  } else if (!runs->empty()) {
    (void)analyze_study(std::move(*runs));  // the statistics take whatever the reader accepts
  }
  return 0;
}
