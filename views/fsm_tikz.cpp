#include "views/fsm_tikz.h"

#include <QStringList>

#include "core/modules/module_registry.h"
#include "views/fsm_labels.h"
#include "views/state_colours.h"

namespace automode::views {

namespace {

constexpr double kPtPerUnit = 0.6;  // about a paper column for a 4-state graph

QString num(double v) { return QString::number(v, 'f', 2); }
QString point(QPointF p) { return QString("(%1, %2)").arg(num(p.x()), num(p.y())); }

// "$\alpha=5$" for each parameter: the paper-dialect names are TeX's (tau, alpha, beta, xi, eta)
QString tikz_params(const ModuleSpec* module, const ModuleParams& params) {
  QStringList parts;
  for (const auto& [key, value] : params.values) {
    const ParameterSpec* spec = module ? module->param(key) : nullptr;
    const QString name = spec ? "\\" + qstr(spec->named_flag) : "\\mathrm{" + tikz_escape(QString::fromStdString(key)) + "}";
    parts << QString("$%1=%2$").arg(name, value_text(value));
  }
  return parts.join(' ');
}

QString text_colour_on(const QColor& fill) {
  const double luminance = 0.299 * fill.red() + 0.587 * fill.green() + 0.114 * fill.blue();
  return luminance > 140 ? "black" : "white";
}

}  // namespace

QString tikz_escape(const QString& text) {
  QString out;
  for (const QChar c : text) {
    switch (c.unicode()) {
      case '\\': out += "\\textbackslash{}"; break;
      case '{': out += "\\{"; break;
      case '}': out += "\\}"; break;
      case '$': out += "\\$"; break;
      case '&': out += "\\&"; break;
      case '#': out += "\\#"; break;
      case '^': out += "\\^{}"; break;
      case '_': out += "\\_"; break;
      case '%': out += "\\%"; break;
      case '~': out += "\\textasciitilde{}"; break;
      default: out += c;
    }
  }
  return out;
}

QString fsm_tikz(const FsmDrawing& d, const QString& comment) {
  const int n = static_cast<int>(d.fsm.states.size());
  QString tex;
  tex += "% AutoMoDe PFSM, drawn by AutoMoDe Studio\n";
  if (!comment.isEmpty()) tex += "% " + QString(comment).replace('\n', ' ') + "\n";
  tex += "\\documentclass[tikz, border=4pt]{standalone}\n"
         "\\usetikzlibrary{shapes.geometric, arrows.meta}\n";
  for (int i = 0; i < n; ++i) {
    const QColor c = state_colour(i);
    tex += QString("\\definecolor{state%1}{RGB}{%2,%3,%4}\n").arg(i).arg(c.red()).arg(c.green()).arg(c.blue());
  }
  tex += "\\begin{document}\n"
         "\\begin{tikzpicture}[x=" + num(kPtPerUnit) + "pt, y=-" + num(kPtPerUnit) + "pt,\n"
         "  state/.style={ellipse, draw, align=center, font=\\small, inner sep=1pt},\n"
         "  initial/.style={double, double distance=2pt},\n"
         "  transition/.style={-{Stealth[length=6pt]}, draw=black!75, semithick},\n"
         "  condition/.style={draw=black!45, fill=white, align=center, font=\\footnotesize, inner sep=2pt}]\n";
  for (int i = 0; i < n; ++i) {
    const PfsmState& s = d.fsm.states[i];
    const ModuleSpec* b = find_behaviour(s.behaviour);
    const QSizeF size = d.sizes.value(i);
    QString text = tikz_escape(state_label(d.fsm, i));
    if (const QString params = tikz_params(b, s.params); !params.isEmpty()) text += "\\\\ " + params;
    // one multi-argument arg(): a replaced text is never searched for further placeholders
    tex += QString("  \\node[state%1, fill=state%2, draw=state%2!60!black, text=%3, minimum width=%4pt, minimum "
                   "height=%5pt] (s%2) at %6 {%7};\n")
               .arg(i == 0 ? QString(", initial") : QString(), QString::number(i), text_colour_on(state_colour(i)),
                    num(size.width() * kPtPerUnit), num(size.height() * kPtPerUnit), point(d.centres.value(i)), text);
  }
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < static_cast<int>(d.fsm.states[i].edges.size()); ++j) {
      const PfsmEdge& e = d.fsm.states[i].edges[j];
      if (e.target < 0 || e.target >= n) continue;
      const QPainterPath path = d.edges.value(i).value(j);
      // node names as the ends: TikZ meets each node's border toward the control points
      QString curve = "--";
      if (path.elementCount() >= 4 && path.elementAt(1).type == QPainterPath::CurveToElement)
        curve = QString(".. controls %1 and %2 ..")
                    .arg(point(QPointF(path.elementAt(1).x, path.elementAt(1).y)),
                         point(QPointF(path.elementAt(2).x, path.elementAt(2).y)));
      tex += QString("  \\draw[transition] (s%1) %2 (s%3);\n").arg(QString::number(i), curve, QString::number(e.target));
    }
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < static_cast<int>(d.fsm.states[i].edges.size()); ++j) {
      const PfsmEdge& e = d.fsm.states[i].edges[j];
      if (e.target < 0 || e.target >= n) continue;
      QString text = tikz_escape(condition_label(e.condition));
      if (const QString params = tikz_params(find_condition(e.condition), e.params); !params.isEmpty())
        text += "\\\\ " + params;
      tex += QString("  \\node[condition] at %1 {%2};  % S%3 transition %4\n")
                 .arg(point(d.labels.value(i).value(j)), text, QString::number(i), QString::number(j));
    }
  tex += "\\end{tikzpicture}\n\\end{document}\n";
  return tex;
}

}  // namespace automode::views
