#pragma once
/// The PFSM graph as a standalone LaTeX/TikZ picture (pdflatex compiles it as it is; the
/// tikzpicture can be pasted into a paper that loads TikZ with shapes.geometric and arrows.meta):
/// one \node per state where the canvas draws it, in its colour, the initial state with a double
/// border as on the canvas, one \draw per transition along the canvas's curve, and its label
/// where the canvas puts it (Graphviz's place after an auto layout).
#include <QPainterPath>
#include <QPointF>
#include <QSizeF>
#include <QString>
#include <QVector>

#include "core/fsm/pfsm.h"

namespace automode::views {

/// What the canvas drew, in scene units (y down): per state its centre and size, per transition
/// its curve from border to border (a cubic or quadratic QPainterPath) and its label's centre.
struct FsmDrawing {
  Pfsm fsm;
  QVector<QPointF> centres;
  QVector<QSizeF> sizes;
  QVector<QVector<QPainterPath>> edges;
  QVector<QVector<QPointF>> labels;
};

/// text with LaTeX's special characters escaped (\ { } $ & # ^ _ % ~)
QString tikz_escape(const QString& text);

/// The .tex text; scene units become TikZ units of 0.6 pt (x right, y down as on the canvas).
/// `comment` (the canonical FSM string) goes in a comment on top.
QString fsm_tikz(const FsmDrawing& drawing, const QString& comment = {});

}  // namespace automode::views
