#include "app/test_panel.h"

#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QTableWidget>
#include <QVBoxLayout>
#include <climits>
#include <cmath>

#include "app/seed_test_runner.h"
#include "simulation/evaluation.h"
#include "views/boxplot.h"

namespace automode::studio {

namespace {
QString score_text(double x) { return std::isnan(x) ? QStringLiteral("–") : QString::number(x, 'g', 6); }
}  // namespace

TestPanel::TestPanel(QWidget* parent) : QWidget(parent), runner_(new SeedTestRunner(this)) {
  count_ = new QSpinBox;
  count_->setObjectName("seedCount");
  count_->setRange(1, 100000);
  count_->setValue(10);
  first_ = new QSpinBox;
  first_->setObjectName("firstSeed");
  first_->setRange(0, INT_MAX);
  first_->setValue(1);
  jobs_ = new QSpinBox;
  jobs_->setObjectName("jobs");
  jobs_->setRange(1, 1024);
  jobs_->setValue(default_jobs());
  auto* form = new QFormLayout;
  form->addRow(tr("Seeds"), count_);
  form->addRow(tr("First seed"), first_);
  form->addRow(tr("Threads"), jobs_);

  run_ = new QPushButton(tr("Run"));
  run_->setObjectName("run");
  cancel_ = new QPushButton(tr("Cancel"));
  cancel_->setObjectName("cancel");
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(run_);
  buttons->addWidget(cancel_);

  progress_ = new QProgressBar;
  progress_->setObjectName("progress");
  progress_->setRange(0, 1);
  progress_->setValue(0);
  status_ = new QLabel;
  status_->setObjectName("status");
  status_->setWordWrap(true);

  table_ = new QTableWidget(0, 2);
  table_->setObjectName("scores");
  table_->setHorizontalHeaderLabels({tr("Seed"), tr("F")});
  table_->horizontalHeader()->setStretchLastSection(true);
  table_->verticalHeader()->setVisible(false);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setToolTip(tr("Double-click a seed to replay it"));

  mean_ = new QLabel;
  mean_->setObjectName("mean");
  median_ = new QLabel;
  median_->setObjectName("median");
  auto* stats = new QHBoxLayout;
  stats->addWidget(mean_);
  stats->addWidget(median_);

  boxplot_ = new views::ScoreBoxplot;
  boxplot_->setObjectName("boxplot");
  boxplot_->setLabel(tr("F"));

  // three columns, so the panel fits a short dock under the editor and the arena
  auto* controls = new QVBoxLayout;
  controls->addLayout(form);
  controls->addLayout(buttons);
  controls->addWidget(progress_);
  controls->addWidget(status_);
  controls->addLayout(stats);
  controls->addStretch(1);
  auto* layout = new QHBoxLayout(this);
  layout->addLayout(controls, 2);
  layout->addWidget(table_, 2);
  layout->addWidget(boxplot_, 3);

  connect(run_, &QPushButton::clicked, this, [this] { run(); });
  connect(cancel_, &QPushButton::clicked, this, &TestPanel::cancel);
  connect(runner_, &SeedTestRunner::progress, this, [this](int done, int total) {
    progress_->setRange(0, total);
    progress_->setValue(done);
  });
  connect(runner_, &SeedTestRunner::finished, this, [this](const SeedTestResult& r) {
    showResult(r);
    updateButtons();
    emit testFinished(r);
  });
  connect(table_, &QTableWidget::cellDoubleClicked, this, [this](int row, int) {
    if (const QTableWidgetItem* item = table_->item(row, 0))
      emit replayRequested(item->data(Qt::UserRole).toULongLong());
  });
  mean_->setText(tr("mean F: –"));
  median_->setText(tr("median F: –"));
  updateButtons();
}

TestPanel::~TestPanel() = default;

void TestPanel::setWorld(std::shared_ptr<const World> world) {
  world_ = std::move(world);
  last_.reset();
  table_->setRowCount(0);
  boxplot_->setScores({});
  mean_->setText(tr("mean F: –"));
  median_->setText(tr("median F: –"));
  status_->clear();
  updateButtons();
}

void TestPanel::setDesign(const QString& text) {
  design_ = text;
  updateButtons();
}

void TestPanel::setSeedCount(int count) { count_->setValue(count); }
void TestPanel::setFirstSeed(quint64 seed) { first_->setValue(static_cast<int>(std::min<quint64>(seed, INT_MAX))); }
void TestPanel::setJobs(int jobs) { jobs_->setValue(jobs); }
bool TestPanel::running() const { return runner_->running(); }

bool TestPanel::run() {
  if (!runner_->start(world_, design_, static_cast<quint64>(first_->value()), count_->value(), jobs_->value())) {
    status_->setText(tr("Cannot run: %1").arg(runner_->lastError()));
    return false;
  }
  status_->setText(tr("Running %1 seeds…").arg(count_->value()));
  progress_->setRange(0, count_->value());
  progress_->setValue(0);
  updateButtons();
  return true;
}

void TestPanel::cancel() { runner_->cancel(); }

void TestPanel::showResult(const SeedTestResult& r) {
  last_ = r;
  table_->setRowCount(static_cast<int>(r.seeds.size()));
  for (size_t k = 0; k < r.seeds.size(); ++k) {
    auto* seed = new QTableWidgetItem(QString::number(r.seeds[k]));
    seed->setData(Qt::UserRole, QVariant::fromValue<qulonglong>(r.seeds[k]));
    auto* score = new QTableWidgetItem(score_text(r.scores[k]));
    score->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
    for (const auto& f : r.failures)
      if (f.seed == r.seeds[k]) score->setToolTip(f.message);
    table_->setItem(static_cast<int>(k), 0, seed);
    table_->setItem(static_cast<int>(k), 1, score);
  }
  mean_->setText(tr("mean F: %1").arg(score_text(r.mean)));
  median_->setText(tr("median F: %1").arg(score_text(r.median)));
  boxplot_->setScores(r.valid_scores());
  QString status = r.cancelled ? tr("Cancelled after %1 seeds").arg(r.seeds.size())
                               : tr("%1 seeds in %2 s").arg(r.seeds.size()).arg(r.wall_seconds, 0, 'f', 1);
  if (!r.failures.empty())
    status += tr("; %1 failed (first: seed %2: %3)").arg(r.failures.size()).arg(r.failures[0].seed).arg(r.failures[0].message);
  status_->setText(status);
  progress_->setValue(static_cast<int>(r.seeds.size()));
}

void TestPanel::updateButtons() {
  const bool busy = runner_->running();
  run_->setEnabled(!busy && world_ && !design_.trimmed().isEmpty());
  cancel_->setEnabled(busy);
  count_->setEnabled(!busy);
  first_->setEnabled(!busy);
  jobs_->setEnabled(!busy);
}

}  // namespace automode::studio
