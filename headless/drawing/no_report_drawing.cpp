// The engine build's drawing (no Qt on a cluster node, docs/cluster.md): the tables are written,
// the plots are left to the studio build, and the user is told so.
#include <filesystem>

#include "core/util/file_write.h"
#include "headless/drawing/report_drawing.h"

namespace automode::cli {

std::string drawing_unavailable() {
  return "this automode was built without Qt (the engine build), so it draws no plots; run the same command with "
         "the studio build's automode to draw them";
}

Expected<std::vector<std::string>> write_study_report_files(const StudyAnalysis& analysis, const StudyInfo&,
                                                            const std::string& report_dir, const std::string&) {
  if (auto made = ensure_directory(report_dir); !made) return made.error();
  std::vector<std::string> written;
  for (const ReportTable& t : study_report_tables(analysis)) {
    auto w = write_file_atomically((std::filesystem::path(report_dir) / t.file).string(), t.content);
    if (!w) return w.error();
    written.push_back(t.file);
  }
  return written;
}

void write_fidelity_scatters(const FidelityRun&, const std::string&, const std::string&) {}

}  // namespace automode::cli
