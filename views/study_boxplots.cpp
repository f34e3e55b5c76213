#include "views/study_boxplots.h"

#include <algorithm>
#include <cmath>

namespace automode::views {

namespace {

bool is_simulation(const std::string& env) { return env == "simulation"; }

// environments with runs on `task`: the wide ones first, simulation last
std::vector<std::string> task_environments(const StudyAnalysis& a, const std::string& task) {
  std::vector<std::string> out;
  for (bool sim : {false, true})
    for (const std::string& env : a.environments)
      if (is_simulation(env) == sim &&
          std::any_of(a.boxes.begin(), a.boxes.end(), [&](const BoxSummary& b) { return b.environment == env && b.task == task; }))
        out.push_back(env);
  return out;
}

}  // namespace

bool task_minimised(const StudyAnalysis& a, const std::string& task) {
  // runs.csv carries no direction; a run's cost is −F for a maximised task and F for a minimised one
  for (const RunRecord& r : a.runs)
    if (r.task == task && !r.major_failure() && std::isfinite(r.score) && r.score != 0) return r.cost == r.score;
  return false;
}

QColor method_colour(size_t j) {
  static const QColor palette[] = {QColor(0, 114, 178),  QColor(213, 94, 0),  QColor(0, 158, 115), QColor(204, 121, 167),
                                   QColor(230, 159, 0),  QColor(86, 180, 233), QColor(120, 120, 120)};
  return palette[j % (sizeof(palette) / sizeof(palette[0]))];
}

std::vector<BoxSeries> task_box_series(const StudyAnalysis& a, const std::string& task) {
  std::vector<BoxSeries> out;
  const std::vector<std::string> envs = task_environments(a, task);
  for (size_t j = 0; j < a.methods.size(); ++j)
    for (const std::string& env : envs) {
      const BoxSummary* s = a.box(env, task, a.methods[j]);
      if (!s) continue;
      BoxSeries series;
      series.label = QString::fromStdString(a.methods[j]);
      series.stats = s->stats;
      series.width = is_simulation(env) ? BoxWidth::Narrow : BoxWidth::Wide;
      series.colour = method_colour(j);
      series.failures = s->failures;
      out.push_back(std::move(series));
    }
  return out;
}

QString task_box_legend(const StudyAnalysis& a, const std::string& task) {
  QStringList wide, narrow;
  for (const std::string& env : task_environments(a, task))
    (is_simulation(env) ? narrow : wide) << QString::fromStdString(env);
  QStringList parts;
  if (!wide.isEmpty()) parts << QStringLiteral("wide: ") + wide.join(QStringLiteral(", "));
  if (!narrow.isEmpty()) parts << QStringLiteral("narrow: ") + narrow.join(QStringLiteral(", "));
  return parts.join(QStringLiteral(" \u00b7 "));
}

QSize task_boxplot_size(const StudyAnalysis& a, const std::string& task) {
  const int boxes = static_cast<int>(task_box_series(a, task).size());
  return {std::clamp(120 + 70 * boxes, 420, 1600), 400};
}

BoxplotLayout paint_task_boxplots(QPainter& painter, const QRectF& area, const StudyAnalysis& a, const std::string& task) {
  BoxplotOptions o;
  o.title = QString::fromStdString(task) + QStringLiteral(" \u2014 ") + task_box_legend(a, task);
  o.y_label = QStringLiteral("F");
  o.lower_is_better = task_minimised(a, task);
  return paint_boxplots(painter, area, task_box_series(a, task), o);
}

}  // namespace automode::views
