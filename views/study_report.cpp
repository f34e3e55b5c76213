#include "views/study_report.h"

#include <QDir>
#include <QFile>
#include <QSaveFile>
#include <cmath>

#include "core/version.h"
#include "views/expected_rank_plot.h"
#include "views/offscreen_render.h"
#include "views/study_boxplots.h"

namespace automode::views {

namespace {

std::string html_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string shown(double v, int digits = 4) {
  if (std::isnan(v)) return "NA";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return QString::number(v, 'g', digits).toStdString();
}

void replace_all(std::string& s, const std::string& from, const std::string& to) {
  for (size_t pos = 0; (pos = s.find(from, pos)) != std::string::npos; pos += to.size()) s.replace(pos, from.size(), to);
}

// the <svg> element of an SVG document, its ids prefixed so that several can share one page
std::string inline_svg(std::string svg, const std::string& prefix) {
  const size_t start = svg.find("<svg");
  if (start == std::string::npos) return {};
  svg.erase(0, start);
  replace_all(svg, "id=\"", "id=\"" + prefix);
  replace_all(svg, "url(#", "url(#" + prefix);
  replace_all(svg, "href=\"#", "href=\"#" + prefix);
  return svg;
}

bool save_text(const QString& path, const std::string& text, QString* error) {
  QSaveFile f(path);  // a temporary beside the target, renamed on commit
  if (!f.open(QIODevice::WriteOnly) || f.write(text.data(), static_cast<qint64>(text.size())) != static_cast<qint64>(text.size()) ||
      !f.commit()) {
    *error = path + QStringLiteral(": cannot write the file");
    return false;
  }
  return true;
}

std::string read_all(const QString& path) {
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly)) return {};
  return f.readAll().toStdString();
}

// R's notch; where the plot cuts it at the whiskers, what it draws
std::string notch_cell(const BoxStats& b) {
  std::string cell = shown(b.notch_low, 4) + " &ndash; " + shown(b.notch_high, 4);
  const DrawnNotch n = drawn_notch(b);
  if (n.clipped) cell += " (drawn " + shown(n.low, 4) + " &ndash; " + shown(n.high, 4) + ", cut at the whiskers)";
  return cell;
}

std::string expected_rank_file(const RankAnalysis& r) {
  return "expected-ranks-" + report_file_part(r.environment) + (r.within_task ? "-within-task" : "") + ".svg";
}

std::string boxplot_file(const std::string& task) { return "boxplots-" + report_file_part(task) + ".svg"; }

const std::string* find_svg(const std::vector<ReportSvg>& svgs, const std::string& file) {
  for (const ReportSvg& s : svgs)
    if (s.file == file) return &s.svg;
  return nullptr;
}

std::string figure(const std::vector<ReportSvg>& svgs, const std::string& file, int& counter) {
  const std::string* svg = find_svg(svgs, file);
  if (!svg) return "<p class=\"missing\">(" + html_escape(file) + " not drawn)</p>\n";
  return "<figure>" + inline_svg(*svg, "s" + std::to_string(++counter) + "-") + "<figcaption><a href=\"" +
         html_escape(file) + "\">" + html_escape(file) + "</a></figcaption></figure>\n";
}

std::string rank_section(const RankAnalysis& r, double alpha, const std::vector<ReportSvg>& svgs, int& counter) {
  std::string h = "<h3>" + html_escape(r.environment) + "</h3>\n";
  h += figure(svgs, expected_rank_file(r), counter);
  h += "<p>" + html_escape(expected_rank_caption(expected_rank_plot(r, alpha)).toStdString()) + "; t<sub>1&minus;&alpha;/2, " +
       std::to_string(r.t_df) + "</sub> = " + shown(r.t_quantile, 7) + ", CD = " + shown(r.critical_difference, 6) +
       " in rank-sum units.</p>\n";
  h += "<table><tr><th>method</th><th>R<sub>j</sub></th><th>R&#772;<sub>j</sub></th><th>R&#772;<sub>j</sub> &minus; "
       "CD&#772;/2</th><th>R&#772;<sub>j</sub> + CD&#772;/2</th></tr>\n";
  for (size_t j : r.by_expected_rank())
    h += "<tr><td>" + html_escape(r.methods[j]) + "</td><td>" + shown(r.rank_sums[j], 6) + "</td><td>" +
         shown(r.expected_ranks[j]) + "</td><td>" + shown(r.ci_low(j)) + "</td><td>" + shown(r.ci_high(j)) + "</td></tr>\n";
  return h + "</table>\n";
}

}  // namespace

std::string report_file_part(const std::string& name) {
  std::string out;
  for (char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' || c == '.' || c == '_';
    out += ok ? c : '_';
  }
  while (!out.empty() && out.front() == '.') out.erase(out.begin());
  return out.empty() ? "_" : out;
}

std::string study_report_html(const StudyAnalysis& a, const StudyInfo& info, const std::vector<ReportSvg>& svgs,
                              const std::string& source) {
  const std::string name = info.name.empty() ? std::string("(unnamed study)") : info.name;
  std::string h =
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>Study report \u2014 " +
      html_escape(name) +
      "</title>\n<style>\n"
      "body{font-family:sans-serif;max-width:1100px;margin:2em auto;padding:0 1em;color:#222}\n"
      "table{border-collapse:collapse;margin:.5em 0 1.5em}th,td{border:1px solid #ccc;padding:.2em .6em;text-align:right}\n"
      "th{background:#f2f2f2}td:first-child,th:first-child{text-align:left}\n"
      "table.meta td{text-align:left}figure{margin:1em 0}figure svg{max-width:100%;height:auto}\n"
      "figcaption{font-size:.85em;color:#666}.note{color:#555;font-size:.92em}\n"
      "</style>\n</head>\n<body>\n<h1>Study report: " +
      html_escape(name) + "</h1>\n";
  if (!info.description.empty()) h += "<p>" + html_escape(info.description) + "</p>\n";
  std::string versions;
  for (const std::string& v : a.versions) versions += (versions.empty() ? "" : ", ") + v;
  auto join = [](const std::vector<std::string>& v) {
    std::string s;
    for (const std::string& x : v) s += (s.empty() ? "" : ", ") + x;
    return s;
  };
  h += "<table class=\"meta\">\n";
  auto meta = [&](const std::string& k, const std::string& v) {
    h += "<tr><th>" + k + "</th><td>" + html_escape(v) + "</td></tr>\n";
  };
  meta("study", name);
  if (!info.format.empty()) meta("format", info.format);
  meta("seed", info.seed.empty() ? std::string("(no study.json)") : info.seed);
  if (!source.empty()) meta("directory", source);
  meta("runs", std::to_string(a.runs.size()));
  meta("environments", join(a.environments));
  meta("tasks", join(a.tasks));
  meta("methods", join(a.methods));
  meta("automode version of the runs", versions);
  if (!info.version.empty()) meta("automode version that started the study", info.version);
  meta("report written by", std::string("automode ") + kAutomodeVersion);
  meta("significance level", shown(a.alpha));
  h += "</table>\n";

  int counter = 0;
  h += "<h2>Aggregate: Friedman test, task as blocking factor</h2>\n"
       "<p class=\"note\">Costs: &minus;F for maximised tasks, F for minimised ones, +&infin; for a major failure. "
       "Blocks are the (task, run index) pairs; in each block the methods are ranked (1 = best, ties averaged). "
       "R&#772;<sub>j</sub> = R<sub>j</sub>/b; the bars are R&#772;<sub>j</sub> &plusmn; CD&#772;/2 with Conover's "
       "critical difference CD&#772; = CD/b, so two bars that do not overlap mark a significant difference.</p>\n";
  for (const RankAnalysis& r : a.rankings) h += rank_section(r, a.alpha, svgs, counter);
  if (!a.within_task.empty()) {
    h += "<h2>Sensitivity check: ranked within task</h2>\n"
         "<p class=\"note\">All results of a task ranked together (Friedman with replicates, Mack&ndash;Skillings "
         "statistic), ranks divided by the number of runs; b = tasks, CD from the per-task mean ranks.</p>\n";
    for (const RankAnalysis& r : a.within_task) h += rank_section(r, a.alpha, svgs, counter);
  }

  h += "<h2>Per task</h2>\n<p class=\"note\">Notched boxes with R's boxplot.stats conventions on the task's own F; "
       "wide boxes: pseudo-reality or tracking logs, narrow boxes: simulation. Major failures are left out of the "
       "boxes and drawn as X marks. The table gives R's notches (median &plusmn; 1.58&middot;IQR/&radic;n); a notch that "
       "reaches beyond the whiskers (too few runs) is drawn cut at them, and the plot and the table say so.</p>\n";
  for (const std::string& task : a.tasks) {
    h += "<h3>" + html_escape(task) + "</h3>\n" + figure(svgs, boxplot_file(task), counter);
    h += "<table><tr><th>method</th><th>environment</th><th>n</th><th>median</th><th>mean</th><th>lower hinge</th>"
         "<th>upper hinge</th><th>notch</th><th>major failures</th></tr>\n";
    for (const std::string& m : a.methods)
      for (const std::string& env : a.environments)
        if (const BoxSummary* s = a.box(env, task, m))
          h += "<tr><td>" + html_escape(m) + "</td><td>" + html_escape(env) + "</td><td>" + std::to_string(s->stats.n) +
               "</td><td>" + shown(s->stats.median, 6) + "</td><td>" + shown(s->mean, 6) + "</td><td>" +
               shown(s->stats.lower_hinge, 6) + "</td><td>" + shown(s->stats.upper_hinge, 6) + "</td><td>" +
               notch_cell(s->stats) + "</td><td>" +
               std::to_string(s->failures) + "</td></tr>\n";
    h += "</table>\n";
  }

  h += "<h2>Dropped blocks</h2>\n";
  for (const std::string& note : a.notes) h += "<p class=\"note\">" + html_escape(note) + "</p>\n";
  if (a.dropped.empty()) {
    h += "<p>None: every (task, run index) block was complete.</p>\n";
  } else {
    h += "<p>A block lacking a method's run is left out of the Friedman test (its runs still count in the boxes).</p>\n"
         "<table><tr><th>environment</th><th>task</th><th>run index</th><th>missing</th></tr>\n";
    for (const DroppedBlock& d : a.dropped)
      h += "<tr><td>" + html_escape(d.environment) + "</td><td>" + html_escape(d.task) + "</td><td>" +
           std::to_string(d.run_index) + "</td><td>" + html_escape(join(d.missing)) + "</td></tr>\n";
    h += "</table>\n";
  }
  h += "<h2>Tables</h2>\n<ul>\n";
  for (const ReportTable& t : study_report_tables(a)) h += "<li><a href=\"" + t.file + "\">" + t.file + "</a></li>\n";
  h += "</ul>\n</body>\n</html>\n";
  return h;
}

Expected<std::vector<std::string>> write_study_report(const StudyAnalysis& a, const StudyInfo& info,
                                                      const std::string& report_dir, const std::string& source) {
  const QString dir = QString::fromStdString(report_dir);
  if (!QDir().mkpath(dir)) return Error{report_dir + ": cannot create the directory"};
  auto path = [&](const std::string& file) { return QDir(dir).filePath(QString::fromStdString(file)); };
  std::vector<std::string> written;
  QString error;
  auto text = [&](const std::string& file, const std::string& content) {
    if (!save_text(path(file), content, &error)) return false;
    written.push_back(file);
    return true;
  };
  std::vector<ReportSvg> svgs;
  // an SVG and a PNG of the same painting; the SVG is kept for the page
  auto plot = [&](const std::string& svg_file, QSize size, const PaintFunction& paint, const QString& title) {
    const std::string base = svg_file.substr(0, svg_file.size() - 4), png_file = base + ".png";
    if (!render_svg_and_png(path(base), size, paint, &error, title)) return false;
    svgs.push_back({svg_file, read_all(path(svg_file))});
    written.insert(written.end(), {svg_file, png_file});
    return true;
  };
  auto failed = [&]() { return Error{error.toStdString()}; };

  for (const ReportTable& t : study_report_tables(a))
    if (!text(t.file, t.content)) return failed();
  std::vector<const RankAnalysis*> rankings;
  for (const RankAnalysis& r : a.rankings) rankings.push_back(&r);
  for (const RankAnalysis& r : a.within_task) rankings.push_back(&r);
  for (const RankAnalysis* r : rankings) {
    const ExpectedRankPlot p = expected_rank_plot(
        *r, a.alpha, QString::fromStdString(r->environment) + (r->within_task ? QStringLiteral(", ranked within task") : QString()));
    if (!plot(expected_rank_file(*r), expected_rank_plot_size(p), [&](QPainter& painter, QRectF area) { paint_expected_ranks(painter, area, p); },
              QStringLiteral("Expected ranks, ") + p.title))
      return failed();
  }
  for (const std::string& task : a.tasks)
    if (!plot(boxplot_file(task), task_boxplot_size(a, task),
              [&](QPainter& painter, QRectF area) { paint_task_boxplots(painter, area, a, task); },
              QStringLiteral("Boxplots, ") + QString::fromStdString(task)))
      return failed();
  // last, so a complete page means a complete directory
  if (!text("report.html", study_report_html(a, info, svgs, source))) return failed();
  return written;
}

}  // namespace automode::views
