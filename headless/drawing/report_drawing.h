#pragma once
/// What the CLI draws with the studio's painters (views/, Qt, offscreen): the study report's plots
/// and the fidelity scatters. The engine build (no Qt, docs/cluster.md) links a version of these
/// that writes what needs no painter and says what it left out, so the commands run everywhere.
#include <string>
#include <vector>

#include "experiments/analysis/study_analysis.h"
#include "core/util/expected.h"
#include "headless/fidelity_report.h"

namespace automode::cli {

/// Empty when this automode draws; otherwise one sentence saying why not and where to draw.
std::string drawing_unavailable();

/// The study report in `report_dir`: its tables, plots (SVG and PNG) and report.html; without Qt
/// the tables only. The files written, in order.
Expected<std::vector<std::string>> write_study_report_files(const StudyAnalysis& analysis, const StudyInfo& info,
                                                            const std::string& report_dir, const std::string& source);

/// One scatter per task, `out_dir`/scatter-<task>.svg and .png; nothing without Qt. Throws
/// UsageError when a plot cannot be written.
void write_fidelity_scatters(const FidelityRun& run, const std::string& out_dir, const std::string& reference_label);

}  // namespace automode::cli
