// The studio build's drawing: views/ painters on an offscreen QGuiApplication.
#include <QGuiApplication>
#include <QString>
#include <cctype>
#include <filesystem>

#include "headless/cli_error.h"
#include "headless/drawing/offscreen_qt.h"
#include "headless/drawing/report_drawing.h"
#include "views/fidelity_scatter.h"
#include "views/offscreen_render.h"
#include "views/study_report.h"

namespace automode::cli {

namespace {
// "SCA" → "sca", "my task" → "my-task": a file name part
std::string file_part(const std::string& name) {
  std::string s;
  for (char c : name) s += std::isalnum(static_cast<unsigned char>(c)) ? static_cast<char>(std::tolower(c)) : '-';
  return s.empty() ? std::string("task") : s;
}
}  // namespace

std::string drawing_unavailable() { return {}; }

Expected<std::vector<std::string>> write_study_report_files(const StudyAnalysis& analysis, const StudyInfo& info,
                                                            const std::string& report_dir, const std::string& source) {
  const auto app = start_offscreen_qt();  // fonts for the painters
  return views::write_study_report(analysis, info, report_dir, source);
}

void write_fidelity_scatters(const FidelityRun& run, const std::string& out_dir, const std::string& reference_label) {
  const auto app = start_offscreen_qt();  // fonts for the painter
  for (const ReferenceTask& task : run.reference->tasks) {
    views::FidelityScatterOptions o;
    o.reference_label = QString::fromStdString(reference_label);
    o.lower_is_better = task.definition.objective.direction == Direction::Min;
    const views::PaintFunction paint = [&](QPainter& p, QRectF area) {
      views::paint_fidelity_scatter(p, area, run.analysis, task.name, o);
    };
    const std::string base = (std::filesystem::path(out_dir) / ("scatter-" + file_part(task.name))).string();
    QString error;
    const QString title = QString::fromStdString(task.name + ": median here against " + reference_label);
    if (!views::render_svg_and_png(QString::fromStdString(base), views::fidelity_scatter_size(), paint, &error, title))
      throw UsageError(error.toStdString());
  }
}

}  // namespace automode::cli
