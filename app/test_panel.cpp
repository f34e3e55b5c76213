#include "app/test_panel.h"

#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QTabWidget>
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

QTableWidget* make_table(const QStringList& headers, const char* name) {
  auto* t = new QTableWidget(0, static_cast<int>(headers.size()));
  t->setObjectName(name);
  t->setHorizontalHeaderLabels(headers);
  t->horizontalHeader()->setStretchLastSection(true);
  t->horizontalHeader()->setSectionResizeMode(QHeaderView::Interactive);
  t->verticalHeader()->setVisible(false);
  t->verticalHeader()->setDefaultSectionSize(t->fontMetrics().height() + 6);  // more rows in a short dock
  t->setEditTriggers(QAbstractItemView::NoEditTriggers);
  t->setSelectionBehavior(QAbstractItemView::SelectRows);
  t->setSelectionMode(QAbstractItemView::SingleSelection);
  t->setWordWrap(false);
  t->setTextElideMode(Qt::ElideRight);
  return t;
}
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

  title_ = new QLabel(tr("No test yet"));
  title_->setObjectName("resultTitle");
  title_->setWordWrap(true);
  title_->setTextFormat(Qt::RichText);
  stale_ = new QLabel;
  stale_->setObjectName("stale");
  stale_->setWordWrap(true);
  stale_->setStyleSheet("QLabel { background: #fff1cc; color: #6b4700; border: 1px solid #e0b84d; padding: 2px 4px; }");
  stale_->hide();

  table_ = make_table({tr("Seed"), tr("F")}, "scores");
  table_->setToolTip(tr("Double-click a seed to replay it"));
  history_table_ = make_table({tr("Design"), tr("Task"), tr("Seeds"), tr("Mean F"), tr("Median F")}, "history");
  history_table_->setToolTip(tr("Tick up to %1 tests to compare them; select one to see its seeds").arg(TestHistory::kMaxTicked));
  history_table_->setColumnWidth(0, 150);
  history_table_->setColumnWidth(1, 60);
  history_table_->setColumnWidth(2, 80);
  history_table_->setColumnWidth(3, 70);
  tabs_ = new QTabWidget;
  tabs_->setObjectName("resultTabs");
  tabs_->addTab(table_, tr("Seeds"));
  tabs_->addTab(history_table_, tr("History"));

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
  controls->addStretch(1);
  auto* results = new QVBoxLayout;
  results->addWidget(title_);
  results->addWidget(stale_);
  results->addLayout(stats);
  results->addWidget(tabs_, 1);
  auto* layout = new QHBoxLayout(this);
  layout->addLayout(controls, 2);
  layout->addLayout(results, 3);
  layout->addWidget(boxplot_, 3);

  connect(run_, &QPushButton::clicked, this, [this] { run(); });
  connect(cancel_, &QPushButton::clicked, this, &TestPanel::cancel);
  connect(runner_, &SeedTestRunner::progress, this, [this](int done, int total) {
    progress_->setRange(0, total);
    progress_->setValue(done);
  });
  connect(runner_, &SeedTestRunner::finished, this, [this](const SeedTestResult& result) {
    SeedTestResult r = result;
    r.design_name = design_name_;
    last_ = r;
    const size_t index = history_.add(r);
    showResult(r, history_.entries()[index].number);
    refreshHistory();
    refreshComparison();
    updateButtons();
    emit testFinished(r);
  });
  connect(table_, &QTableWidget::cellDoubleClicked, this, [this](int row, int) {
    const QTableWidgetItem* item = table_->item(row, 0);
    if (!item || !shown_) return;
    const quint64 seed = item->data(Qt::UserRole).toULongLong();
    QString why;
    if (isStale(*shown_, &why)) {
      status_->setText(tr("Seed %1 belongs to a stale result (%2): load that design to replay it").arg(seed).arg(why));
      return;
    }
    emit replayRequested(seed);
  });
  connect(history_table_, &QTableWidget::itemChanged, this, [this](QTableWidgetItem* item) {
    if (filling_history_ || item->column() != 0) return;
    const size_t index = item->data(Qt::UserRole).toULongLong();
    const bool on = item->checkState() == Qt::Checked;
    if (!setCompared(index, on)) {
      status_->setText(tr("At most %1 tests are compared at once: untick one first").arg(TestHistory::kMaxTicked));
      refreshHistory();
    }
  });
  connect(history_table_, &QTableWidget::currentCellChanged, this, [this](int row, int, int, int) {
    if (filling_history_ || row < 0) return;
    if (const QTableWidgetItem* item = history_table_->item(row, 0)) showHistoryEntry(item->data(Qt::UserRole).toULongLong());
  });
  mean_->setText(tr("mean F: –"));
  median_->setText(tr("median F: –"));
  refreshComparison();
  updateButtons();
}

TestPanel::~TestPanel() = default;

void TestPanel::setWorld(std::shared_ptr<const World> world) {
  world_ = std::move(world);
  updateStale();
  updateButtons();
}

void TestPanel::setDesign(const QString& text) {
  design_ = text;
  updateStale();
  updateButtons();
}

void TestPanel::setDesignName(const QString& name) { design_name_ = name; }

void TestPanel::setSeedCount(int count) { count_->setValue(count); }
void TestPanel::setFirstSeed(quint64 seed) { first_->setValue(static_cast<int>(std::min<quint64>(seed, INT_MAX))); }
void TestPanel::setJobs(int jobs) { jobs_->setValue(jobs); }
bool TestPanel::running() const { return runner_->running(); }

bool TestPanel::run() {
  if (!runner_->start(world_, design_, static_cast<quint64>(first_->value()), count_->value(), jobs_->value())) {
    status_->setText(tr("Cannot run: %1").arg(runner_->lastError()));
    return false;
  }
  status_->setText(tr("Running %1 seeds of %2…").arg(count_->value()).arg(design_label(design_name_, design_)));
  progress_->setRange(0, count_->value());
  progress_->setValue(0);
  updateButtons();
  return true;
}

void TestPanel::cancel() { runner_->cancel(); }

bool TestPanel::isStale(const SeedTestResult& r, QString* why) const {
  QString reason;
  const QString task = world_ ? QString::fromStdString(world_->task.id) : QString();
  if (r.task_id != task)
    reason = task.isEmpty() ? tr("tested on %1; no task is loaded").arg(r.task_id)
                            : tr("tested on %1; the task is now %2").arg(r.task_id, task);
  else if (r.design.trimmed() != design_.trimmed())
    reason = tr("the design in the editor has changed since this test");
  if (why) *why = reason;
  return !reason.isEmpty();
}

bool TestPanel::shownResultStale() const { return shown_ && isStale(*shown_); }

void TestPanel::showResult(const SeedTestResult& r, int number) {
  shown_ = r;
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
  // which design, task and seeds these scores belong to
  title_->setText(tr("%1<b>%2</b> on %3 \u00b7 %4")
                      .arg(number > 0 ? QStringLiteral("#%1 ").arg(number) : QString())
                      .arg(design_label(r.design_name, r.design).toHtmlEscaped(), r.task_id.toHtmlEscaped(),
                           seeds_label(r).toHtmlEscaped()));
  title_->setToolTip(r.design);
  QString status = r.cancelled ? tr("Cancelled after %1 seeds").arg(r.seeds.size())
                               : tr("%1 seeds in %2 s").arg(r.seeds.size()).arg(r.wall_seconds, 0, 'f', 1);
  if (!r.failures.empty())
    status += tr("; %1 failed (first: seed %2: %3)").arg(r.failures.size()).arg(r.failures[0].seed).arg(r.failures[0].message);
  status_->setText(status);
  progress_->setValue(static_cast<int>(r.seeds.size()));
  updateStale();
}

void TestPanel::updateStale() {
  QString why;
  if (shown_ && isStale(*shown_, &why)) {
    stale_->setText(tr("Stale: %1").arg(why));
    stale_->show();
  } else {
    stale_->hide();
  }
}

bool TestPanel::setCompared(size_t index, bool compared) {
  if (!history_.setTicked(index, compared)) return false;
  refreshHistory();
  refreshComparison();
  return true;
}

void TestPanel::showHistoryEntry(size_t index) {
  if (index < history_.size()) showResult(history_.entries()[index].result, history_.entries()[index].number);
}

void TestPanel::refreshHistory() {
  filling_history_ = true;
  const auto& entries = history_.entries();
  history_table_->setRowCount(static_cast<int>(entries.size()));
  for (size_t k = 0; k < entries.size(); ++k) {
    const int row = static_cast<int>(entries.size() - 1 - k);  // newest on top
    const TestHistoryEntry& e = entries[k];
    auto* design = new QTableWidgetItem(history_.label(k));
    design->setFlags(design->flags() | Qt::ItemIsUserCheckable);
    design->setCheckState(e.ticked ? Qt::Checked : Qt::Unchecked);
    design->setData(Qt::UserRole, QVariant::fromValue<qulonglong>(k));
    design->setToolTip(e.result.design);
    const QStringList cells = {e.result.task_id + (e.result.maximise ? QString() : tr(" (min)")), seeds_label(e.result),
                               score_text(e.result.mean), score_text(e.result.median)};
    history_table_->setItem(row, 0, design);
    for (int c = 0; c < cells.size(); ++c) {
      auto* item = new QTableWidgetItem(cells[c]);
      if (c >= 2) item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
      history_table_->setItem(row, c + 1, item);
    }
  }
  filling_history_ = false;
}

void TestPanel::refreshComparison() {
  boxplot_->setOptions(history_.comparisonOptions());
  boxplot_->setSeries(history_.comparisonSeries());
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
