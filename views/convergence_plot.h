#pragma once
/// A design's convergence (issue 11): the best candidate's estimated F against the simulations
/// used, as a step line, and the elites of each iteration as points; x spans the budget.
#include <QPainter>
#include <QPointF>
#include <QString>
#include <QWidget>
#include <vector>

namespace automode::views {

struct ConvergenceData {
  std::vector<QPointF> best;    ///< (simulations used, estimated F), in order
  std::vector<QPointF> elites;  ///< (simulations used at the iteration's end, its elite's estimated F)
  double budget = 0;            ///< the x axis's end; 0: the last point
  bool lower_is_better = false;
  QString title;
};

void paint_convergence(QPainter& painter, const QRectF& area, const ConvergenceData& data);

class ConvergencePlot : public QWidget {
  Q_OBJECT
 public:
  explicit ConvergencePlot(QWidget* parent = nullptr);
  void setData(ConvergenceData data);
  const ConvergenceData& data() const { return data_; }

  QSize sizeHint() const override { return {340, 200}; }
  QSize minimumSizeHint() const override { return {160, 110}; }

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  ConvergenceData data_;
};

}  // namespace automode::views
