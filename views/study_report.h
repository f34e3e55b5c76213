#pragma once
/// The study report of `automode study analyze` (protocol-and-analysis.md §5): into one directory
/// the contract's CSV tables, the expected-rank and per-task boxplot plots as SVG and PNG, and one
/// self-contained report.html (plots inline as SVG). Every file is written to a temporary and
/// renamed. Needs a QGuiApplication (the offscreen platform will do) for the fonts.
#include <QString>
#include <string>
#include <vector>

#include "experiments/analysis/study_analysis.h"
#include "core/util/expected.h"

namespace automode::views {

/// `name` made safe as a file-name part ("tasks/a b.json" → "tasks_a_b.json").
std::string report_file_part(const std::string& name);

/// The HTML page; `svgs` are the SVG documents to inline, keyed by their file names.
struct ReportSvg {
  std::string file;  ///< e.g. "expected-ranks-pseudo-reality.svg"
  std::string svg;   ///< the whole SVG document as written
};
std::string study_report_html(const StudyAnalysis& analysis, const StudyInfo& info, const std::vector<ReportSvg>& svgs,
                              const std::string& source);

/// `source` is the analysed directory (printed in the report). Returns the files written (names
/// inside `report_dir`), or an error naming the file that could not be written.
Expected<std::vector<std::string>> write_study_report(const StudyAnalysis& analysis, const StudyInfo& info,
                                                      const std::string& report_dir, const std::string& source = {});

}  // namespace automode::views
