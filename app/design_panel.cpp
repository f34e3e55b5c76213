#include "app/design_panel.h"

#include <QComboBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QRegularExpression>
#include <QSpinBox>
#include <QTimer>
#include <QVBoxLayout>
#include <chrono>
#include <climits>

#include "app/design_budget.h"
#include "app/design_runner.h"
#include "app/duration_format.h"
#include "core/version.h"
#include "simulation/evaluation.h"
#include "tasks/task_file.h"
#include "views/convergence_plot.h"

namespace automode::studio {

namespace {
constexpr int kTraceIntervalMs = 500;  ///< the directory is re-read twice a second while the design runs
QString file_safe(QString s) {
  s = s.trimmed();
  s.replace(QRegularExpression("[^A-Za-z0-9_-]+"), "_");
  return s.isEmpty() ? QStringLiteral("task") : s;
}
}  // namespace

QString DesignPanel::defaultOutputDirectory(const QString& method, const QString& task_id, const QDateTime& when) {
  return QStringLiteral("runs/%1-%2-%3").arg(method, file_safe(task_id), when.toString("yyyyMMdd-HHmmss"));
}

DesignPanel::DesignPanel(QWidget* parent) : QWidget(parent), runner_(new DesignRunner(this)) {
  method_ = new QComboBox;
  method_->setObjectName("method");
  method_->addItems({"vanilla", "chocolate", "evostick"});
  method_->setCurrentText("chocolate");
  budget_ = new QSpinBox;
  budget_->setObjectName("budget");
  budget_->setRange(1, 100000000);
  budget_->setSingleStep(1000);
  budget_->setValue(5000);
  budget_min_ = new QLabel;
  budget_min_->setObjectName("budgetMinimum");
  auto* budget_row = new QHBoxLayout;
  budget_row->addWidget(budget_, 1);
  budget_row->addWidget(budget_min_);
  seed_ = new QSpinBox;
  seed_->setObjectName("seed");
  seed_->setRange(1, INT_MAX);  // the CLI's range: 1 … 2^31 − 1
  seed_->setValue(1);
  jobs_ = new QSpinBox;
  jobs_->setObjectName("jobs");
  jobs_->setRange(1, 1024);
  jobs_->setValue(default_jobs());
  dir_ = new QLineEdit;
  dir_->setObjectName("outputDirectory");
  choose_ = new QPushButton(tr("…"));
  choose_->setToolTip(tr("Choose where the design directory goes"));
  auto* dir_row = new QHBoxLayout;
  dir_row->addWidget(dir_, 1);
  dir_row->addWidget(choose_);
  auto* form = new QFormLayout;
  form->addRow(tr("Method"), method_);
  form->addRow(tr("Budget (simulations)"), budget_row);
  form->addRow(tr("Seed"), seed_);
  form->addRow(tr("Threads"), jobs_);
  form->addRow(tr("Output"), dir_row);

  start_ = new QPushButton(tr("Start"));
  start_->setObjectName("start");
  cancel_ = new QPushButton(tr("Cancel"));
  cancel_->setObjectName("cancel");
  resume_ = new QPushButton(tr("Resume…"));
  resume_->setObjectName("resume");
  load_ = new QPushButton(tr("Load result"));
  load_->setObjectName("loadResult");
  load_best_ = new QPushButton(tr("Load current best"));
  load_best_->setObjectName("loadCurrentBest");
  load_best_->setToolTip(tr("Put the best candidate so far into the editor (the design keeps running)"));
  current_best_ = new QLabel(tr("Current best: –"));
  current_best_->setObjectName("currentBest");
  current_best_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  current_best_->setMinimumWidth(80);
  convergence_ = new views::ConvergencePlot;
  convergence_->setObjectName("convergence");
  trace_timer_ = new QTimer(this);
  trace_timer_->setInterval(kTraceIntervalMs);
  load_best_->setEnabled(false);
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(start_);
  buttons->addWidget(cancel_);
  buttons->addWidget(resume_);
  buttons->addWidget(load_);

  progress_ = new QProgressBar;
  progress_->setObjectName("progress");
  progress_->setRange(0, 1);
  progress_->setValue(0);
  auto label = [](const char* name) {
    auto* l = new QLabel;
    l->setObjectName(name);
    return l;
  };
  runs_ = label("runs");
  rate_label_ = label("rate");
  eta_ = label("eta");
  iteration_ = label("iteration");
  alive_ = label("alive");
  best_ = label("best");
  status_ = label("status");
  status_->setWordWrap(true);
  runs_->setWordWrap(true);  // after the end it says why fewer simulations than the budget were used
  auto* figures = new QFormLayout;
  figures->addRow(tr("Simulations"), runs_);
  figures->addRow(tr("Rate"), rate_label_);
  figures->addRow(tr("ETA"), eta_);
  figures->addRow(tr("Iteration"), iteration_);
  figures->addRow(tr("Alive"), alive_);
  figures->addRow(tr("Best so far"), best_);

  // settings on the left, live figures on the right: the panel fits a short dock
  auto* settings = new QVBoxLayout;
  settings->addLayout(form);
  settings->addLayout(buttons);
  settings->addStretch(1);
  auto* live = new QVBoxLayout;
  live->addWidget(progress_);
  live->addLayout(figures);
  live->addWidget(status_);
  live->addStretch(1);
  auto* best_row = new QHBoxLayout;
  best_row->addWidget(current_best_, 1);
  best_row->addWidget(load_best_);
  auto* convergence = new QVBoxLayout;
  convergence->addWidget(convergence_, 1);
  convergence->addLayout(best_row);
  auto* layout = new QHBoxLayout(this);
  layout->addLayout(settings, 2);
  layout->addLayout(live, 2);
  layout->addLayout(convergence, 3);

  connect(start_, &QPushButton::clicked, this, [this] { start(); });
  connect(cancel_, &QPushButton::clicked, this, &DesignPanel::cancel);
  connect(resume_, &QPushButton::clicked, this, &DesignPanel::chooseResume);
  connect(load_, &QPushButton::clicked, this, &DesignPanel::loadResult);
  connect(load_best_, &QPushButton::clicked, this, &DesignPanel::loadCurrentBest);
  connect(trace_timer_, &QTimer::timeout, this, &DesignPanel::refreshTrace);
  connect(choose_, &QPushButton::clicked, this, &DesignPanel::chooseDirectory);
  connect(dir_, &QLineEdit::textEdited, this, [this] { dir_edited_ = true; });
  connect(method_, &QComboBox::currentTextChanged, this, &DesignPanel::refreshDefaultDirectory);
  connect(method_, &QComboBox::currentTextChanged, this, &DesignPanel::applyMinimumBudget);
  connect(budget_, &QSpinBox::valueChanged, this, [this] {
    if (!runner_->running() && trace_.directory().isEmpty()) refreshTrace();
  });
  connect(runner_, &DesignRunner::progress, this, &DesignPanel::onProgress);
  connect(runner_, &DesignRunner::finished, this, &DesignPanel::onFinished);
  connect(runner_, &DesignRunner::failed, this, [this](const QString& m) {
    status_->setText(tr("Failed: %1").arg(m));
    ended();
  });
  connect(runner_, &DesignRunner::cancelled, this, [this] {
    status_->setText(tr("Cancelled: resume %1 to finish it").arg(runner_->dir()));
    ended();
  });
  refreshDefaultDirectory();
  applyMinimumBudget();
  refreshTrace();
  updateButtons();
}

DesignPanel::~DesignPanel() = default;

void DesignPanel::applyMinimumBudget() {
  // the minimum Start would refuse below, shown and enforced as soon as the method is chosen
  const long minimum = method_minimum_budget(method_->currentText().toStdString());
  budget_->setMinimum(static_cast<int>(std::min<long>(minimum, INT_MAX)));
  budget_min_->setText(tr("\u2265 %1").arg(minimum));
  const QString tip = tr("%1 needs at least %2 simulations").arg(method_->currentText()).arg(minimum);
  budget_min_->setToolTip(tip);
  budget_->setToolTip(tip);
}

void DesignPanel::setTask(const QString& task_id, const QString& task_json) {
  task_id_ = task_id;
  task_json_ = task_json;
  refreshDefaultDirectory();
  updateButtons();
}

void DesignPanel::setMethod(const QString& method) { method_->setCurrentText(method); }
void DesignPanel::setBudget(long budget) { budget_->setValue(static_cast<int>(std::min<long>(budget, INT_MAX))); }
void DesignPanel::setSeed(quint64 seed) { seed_->setValue(static_cast<int>(std::min<quint64>(seed, INT_MAX))); }
void DesignPanel::setJobs(int jobs) { jobs_->setValue(jobs); }
void DesignPanel::setOutputDirectory(const QString& dir) {
  dir_->setText(dir);
  dir_edited_ = true;
}
QString DesignPanel::outputDirectory() const { return dir_->text().trimmed(); }
bool DesignPanel::running() const { return runner_->running(); }

double DesignPanel::now() const {
  if (clock_) return clock_();
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

void DesignPanel::refreshDefaultDirectory() {
  if (!dir_edited_) dir_->setText(defaultOutputDirectory(method_->currentText(), task_id_, QDateTime::currentDateTime()));
}

bool DesignPanel::start() {
  if (task_json_.isEmpty()) {
    status_->setText(tr("Choose a task first"));
    return false;
  }
  refreshDefaultDirectory();  // a fresh timestamp for a default directory
  DesignSettings s;
  s.method = method_->currentText().toStdString();
  s.task_name = task_id_.toStdString();
  s.task_text = task_json_.toStdString();
  s.budget = budget_->value();
  s.seed = static_cast<uint64_t>(seed_->value());
  s.version = kAutomodeVersion;
  if (!runner_->start(s, outputDirectory(), jobs_->value())) {
    status_->setText(tr("Cannot start: %1").arg(runner_->lastError()));
    return false;
  }
  began();
  return true;
}

bool DesignPanel::resumeDirectory(const QString& dir) {
  if (!runner_->resume(dir, jobs_->value())) {
    status_->setText(tr("Cannot resume: %1").arg(runner_->lastError()));
    return false;
  }
  began();
  return true;
}

void DesignPanel::began() {
  const DesignSettings& s = runner_->settings();
  rate_.reset();
  rate_.add(now(), 0);
  progress_->setRange(0, static_cast<int>(std::min<long>(s.budget, INT_MAX)));
  progress_->setValue(0);
  progress_->setFormat(QStringLiteral("%p%"));
  runs_->setText(tr("0 / %1").arg(s.budget));
  rate_label_->setText("–");
  eta_->setText("–");
  iteration_->setText("–");
  alive_->setText("–");
  best_->setText("–");
  status_->setText(tr("%1 on %2 in %3").arg(QString::fromStdString(s.method), QString::fromStdString(s.task_name), runner_->dir()));
  trace_.setDirectory(runner_->dir());
  refreshTrace();
  trace_timer_->setInterval(kTraceIntervalMs);
  trace_timer_->start();
  updateButtons();
}

void DesignPanel::ended() {
  // everything the design wrote: one bounded read now, the rest of a long ledger from the timer
  // (refreshTrace stops it once caught up), so the window never freezes on a 200 000-run design
  trace_timer_->setInterval(0);
  refreshTrace();
  if (!trace_timer_->isActive() && !trace_.caughtUp()) trace_timer_->start();
  updateButtons();
}

QString DesignPanel::currentBest() const { return QString::fromStdString(trace_.currentBest()); }

void DesignPanel::refreshTrace() {
  trace_.update();
  if (!runner_->running() && trace_.caughtUp()) trace_timer_->stop();  // nothing more will come
  const Direction direction = taskDirection();
  auto f = [direction](double cost) { return score_of_cost(cost, direction); };
  views::ConvergenceData d;
  for (const ConvergencePoint& p : trace_.best()) d.best.emplace_back(static_cast<double>(p.runs), f(p.cost));
  for (const ConvergencePoint& p : trace_.elites()) d.elites.emplace_back(static_cast<double>(p.runs), f(p.cost));
  // the x axis spans the budget: the design's, or before one the budget box's
  d.budget = static_cast<double>(runner_->settings().budget > 0 ? runner_->settings().budget : budget_->value());
  d.lower_is_better = direction == Direction::Min;
  convergence_->setData(std::move(d));
  const QString best = currentBest();
  if (best.isEmpty()) {
    current_best_->setText(tr("Current best: –"));
    current_best_->setToolTip({});
  } else {
    const ConvergencePoint& p = trace_.best().back();
    const bool evostick = runner_->settings().method == "evostick";
    current_best_->setText(tr("Current best: %1 %2, estimated F %3")
                               .arg(evostick ? tr("generation") : tr("iteration"))
                               .arg(p.iteration)
                               .arg(f(p.cost), 0, 'g', 5));
    current_best_->setToolTip(best);
  }
  load_best_->setEnabled(!best.isEmpty());
}

void DesignPanel::loadCurrentBest() {
  const QString best = currentBest();
  if (!best.isEmpty()) emit designLoaded(best);
}

Direction DesignPanel::taskDirection() const { return task_json_direction(runner_->settings().task_text); }

void DesignPanel::onProgress(const DesignProgress& p) {
  progress_->setRange(0, static_cast<int>(std::min<long>(p.budget, INT_MAX)));
  progress_->setValue(static_cast<int>(std::min<long>(p.runs_done, INT_MAX)));
  runs_->setText(tr("%1 / %2").arg(p.runs_done).arg(p.budget));
  rate_.add(now(), p.runs_done);
  const double r = rate_.rate();
  rate_label_->setText(r > 0 ? tr("%1 simulations/s").arg(r, 0, 'f', r < 10 ? 1 : 0) : QStringLiteral("–"));
  const auto eta = rate_.eta(p.budget - p.runs_done);
  eta_->setText(eta ? format_hms(*eta) : QStringLiteral("–"));
  const bool evostick = runner_->settings().method == "evostick";
  iteration_->setText(p.iteration > 0 ? (evostick ? tr("generation %1") : tr("%1")).arg(p.iteration) : QStringLiteral("–"));
  alive_->setText(p.alive > 0 ? QString::number(p.alive) : QStringLiteral("–"));
  if (p.has_best) {
    const double score = score_of_cost(p.best_mean_cost, taskDirection());
    best_->setText(tr("mean F %1").arg(score, 0, 'g', 6));
  }
}

void DesignPanel::onFinished(const QString& text, double cost, const QString& dir) {
  result_ = text;
  const double score = score_of_cost(cost, taskDirection());
  best_->setText(tr("mean F %1").arg(score, 0, 'g', 6));
  eta_->setText(format_hms(0));
  // what the design used, which a race that ends early leaves below the budget
  const auto use = read_design_budget_use((dir + "/design.json").toStdString());
  if (use) {
    progress_->setRange(0, static_cast<int>(std::min<long>(use->budget, INT_MAX)));
    progress_->setValue(static_cast<int>(std::min<long>(use->used, INT_MAX)));
    progress_->setFormat(tr("%v of %m used"));
    runs_->setText(budget_use_text(use->used, use->budget, use->stop_reason));
  }
  status_->setText(tr("Finished: %1/design.json").arg(dir));
  ended();
  emit designFinished(text, score, dir);
}

void DesignPanel::loadResult() {
  if (!result_.isEmpty()) emit designLoaded(result_);
}

void DesignPanel::cancel() {
  if (!runner_->running()) return;
  runner_->cancel();
  status_->setText(tr("Cancelling after the runs in flight…"));
  cancel_->setEnabled(false);
}

void DesignPanel::updateButtons() {
  const bool busy = runner_->running();
  start_->setEnabled(!busy && !task_json_.isEmpty());
  cancel_->setEnabled(busy);
  resume_->setEnabled(!busy);
  load_->setEnabled(!busy && !result_.isEmpty());
  for (QWidget* w : std::initializer_list<QWidget*>{method_, budget_, seed_, jobs_, dir_, choose_}) w->setEnabled(!busy);
}

void DesignPanel::chooseDirectory() {
  const QString parent = QFileDialog::getExistingDirectory(this, tr("Where the design directory goes"), QStringLiteral("runs"));
  if (parent.isEmpty()) return;
  const QString name = QFileInfo(defaultOutputDirectory(method_->currentText(), task_id_, QDateTime::currentDateTime())).fileName();
  setOutputDirectory(parent + "/" + name);
}

void DesignPanel::chooseResume() {
  const QString dir = QFileDialog::getExistingDirectory(this, tr("Resume a design directory"), QStringLiteral("runs"));
  if (!dir.isEmpty()) resumeDirectory(dir);
}

}  // namespace automode::studio
