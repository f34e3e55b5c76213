#include "app/protocol_panel.h"

#include <QDesktopServices>
#include <QDir>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QProgressBar>
#include <QPushButton>
#include <QRegularExpression>
#include <QSpinBox>
#include <QSplitter>
#include <QSvgWidget>
#include <QTabWidget>
#include <QTableWidget>
#include <QTimer>
#include <QUrl>
#include <QVBoxLayout>

#include "experiments/study/run_schedule.h"
#include "experiments/analysis/study_analysis.h"
#include "simulation/evaluation.h"
#include "views/study_report.h"

namespace automode::studio {

namespace {

QString q(const std::string& s) { return QString::fromStdString(s); }

/// rows of a CSV file after its header (a torn last line counts once it is complete)
int csv_rows(const QString& path) {
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly)) return 0;
  int lines = 0;
  while (!f.atEnd())
    if (f.readLine().endsWith('\n')) ++lines;
  return std::max(0, lines - 1);
}

QString design_status(const QString& dir) {
  if (QFileInfo::exists(dir + "/design.json")) return QObject::tr("done");
  const int runs = csv_rows(dir + "/evaluations.csv");
  if (runs > 0) return QObject::tr("in progress: %1 runs").arg(runs);
  return QObject::tr("not started");
}

// cells elide on the right and show their whole text as a tool tip
void set_row(QTableWidget* t, int row, const QStringList& cells) {
  for (int c = 0; c < cells.size(); ++c) {
    auto* item = new QTableWidgetItem(cells[c]);
    item->setToolTip(cells[c]);
    t->setItem(row, c, item);
  }
}

QTableWidget* make_table(const QStringList& headers) {
  auto* t = new QTableWidget(0, static_cast<int>(headers.size()));
  t->setHorizontalHeaderLabels(headers);
  QHeaderView* h = t->horizontalHeader();
  // short columns fit their contents; the last takes the rest and elides
  for (int c = 0; c + 1 < headers.size(); ++c) h->setSectionResizeMode(c, QHeaderView::ResizeToContents);
  h->setStretchLastSection(true);
  t->verticalHeader()->setVisible(false);
  t->verticalHeader()->setDefaultSectionSize(t->fontMetrics().height() + 6);
  t->setEditTriggers(QAbstractItemView::NoEditTriggers);
  t->setSelectionBehavior(QAbstractItemView::SelectRows);
  t->setWordWrap(false);
  t->setTextElideMode(Qt::ElideMiddle);
  return t;
}

QString file_safe(QString s) {
  s.replace(QRegularExpression("[^A-Za-z0-9_.-]+"), "_");
  return s.isEmpty() ? QStringLiteral("study") : s;
}

}  // namespace

ProtocolPanel::ProtocolPanel(QWidget* parent) : QWidget(parent), runner_(new StudyJobRunner(this)) {
  auto* open_file = new QPushButton(tr("Open study…"));
  open_file->setObjectName("openStudy");
  auto* open_dir = new QPushButton(tr("Open directory…"));
  open_dir->setObjectName("openStudyDirectory");
  open_dir->setToolTip(tr("Open a study's output directory"));
  analyze_ = new QPushButton(tr("Analyse"));
  analyze_->setObjectName("analyse");
  auto* open_report = new QPushButton(tr("Open report.html"));
  run_ = new QPushButton(tr("Run"));
  run_->setObjectName("runStudy");
  run_->setToolTip(tr("Run the open study into the output directory (one that holds this study continues)"));
  resume_ = new QPushButton(tr("Resume"));
  resume_->setObjectName("resumeStudy");
  resume_->setToolTip(tr("Continue the open output directory's study"));
  cancel_ = new QPushButton(tr("Cancel"));
  cancel_->setObjectName("cancelStudy");
  cancel_->setToolTip(tr("Stop after the runs in flight; Resume continues"));
  jobs_ = new QSpinBox;
  jobs_->setObjectName("studyJobs");
  jobs_->setRange(1, 1024);
  jobs_->setValue(default_jobs());
  jobs_->setToolTip(tr("Threads"));
  jobs_->setPrefix(tr("threads "));
  output_ = new QLineEdit;
  output_->setObjectName("studyOutput");
  output_->setPlaceholderText(tr("output directory"));
  output_->setToolTip(tr("Where Run writes the study (study.json, designs/, runs.csv, report/)"));
  auto* choose = new QPushButton(tr("…"));
  choose->setMaximumWidth(32);
  choose->setToolTip(tr("Choose the output directory"));
  title_ = new QLabel(tr("No study open"));
  title_->setObjectName("studyTitle");
  title_->setWordWrap(true);
  message_ = new QLabel;
  message_->setObjectName("studyMessage");
  message_->setWordWrap(true);
  designs_ = make_table({tr("Method"), tr("Task"), tr("Kind"), tr("Design")});
  designs_->setObjectName("studyDesigns");
  roles_ = make_table({tr("Task"), tr("Defined by"), tr("U-Human"), tr("C-Human")});
  roles_->setObjectName("studyRoles");
  roles_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  tabs_ = new QTabWidget;
  tabs_->addTab(designs_, tr("Designs"));
  tabs_->addTab(roles_, tr("Roles"));
  session_ = new QPushButton(tr("C-Human session for the selected role"));
  design_progress_ = new QProgressBar;
  design_progress_->setObjectName("studyDesignProgress");
  design_progress_->setFormat(QString());  // no figures before a study is open
  design_progress_->setRange(0, 1);
  design_progress_->setValue(0);
  design_live_ = new QLabel;
  design_live_->setObjectName("studyDesignLive");
  design_live_->setMinimumWidth(60);
  design_live_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);  // long text is cut, not widening the dock
  assessment_ = new QProgressBar;
  assessment_->setObjectName("studyAssessment");
  assessment_->setFormat(QString());
  plots_ = new QListWidget;
  plots_->setObjectName("studyPlots");
  plot_view_ = new QSvgWidget;
  plot_view_->setMinimumSize(240, 140);
  plot_view_->setAutoFillBackground(true);  // a white page, also before there is a plot
  QPalette white = plot_view_->palette();
  white.setColor(QPalette::Window, Qt::white);
  plot_view_->setPalette(white);
  plot_view_->setToolTip(tr("The report's plots: Analyse writes them, the list chooses one"));

  // the left: what runs and its state; the right: the report. A short dock at 1280x800 leaves
  // about 250 px, so the controls take two rows and the tables the rest
  auto* running = new QHBoxLayout;
  running->addWidget(open_file);
  running->addWidget(open_dir);
  running->addWidget(output_, 1);
  running->addWidget(choose);
  running->addWidget(jobs_);
  for (QPushButton* b : {run_, resume_, cancel_}) running->addWidget(b);
  auto* bars = new QHBoxLayout;
  bars->addWidget(design_progress_, 2);
  bars->addWidget(assessment_, 2);
  bars->addWidget(design_live_, 3);
  auto* left_box = new QWidget;
  auto* left = new QVBoxLayout(left_box);
  left->setContentsMargins(0, 0, 0, 0);
  left->setSpacing(3);
  left->addLayout(running);
  left->addWidget(title_);
  left->addLayout(bars);
  left->addWidget(tabs_, 1);
  auto* bottom = new QHBoxLayout;
  bottom->addWidget(session_);
  bottom->addWidget(message_, 1);
  left->addLayout(bottom);
  auto* report_buttons = new QHBoxLayout;
  report_buttons->addWidget(analyze_);
  report_buttons->addWidget(open_report);
  report_buttons->addStretch(1);
  auto* report = new QHBoxLayout;
  plots_->setMaximumWidth(200);
  plots_->setTextElideMode(Qt::ElideMiddle);
  plots_->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  report->addWidget(plots_, 1);
  report->addWidget(plot_view_, 3);
  auto* right_box = new QWidget;
  auto* right = new QVBoxLayout(right_box);
  right->setContentsMargins(0, 0, 0, 0);
  right->setSpacing(3);
  right->addLayout(report_buttons);
  right->addLayout(report, 1);
  auto* split = new QSplitter(Qt::Horizontal);
  split->setObjectName("protocolSplit");
  split->addWidget(left_box);
  split->addWidget(right_box);
  split->setStretchFactor(0, 3);
  split->setStretchFactor(1, 2);
  split->setChildrenCollapsible(false);
  split->setSizes({720, 480});
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->addWidget(split);

  refresh_ = new QTimer(this);
  refresh_->setInterval(2000);  // a study run by the CLI writes the directory meanwhile
  connect(refresh_, &QTimer::timeout, this, &ProtocolPanel::refresh);
  connect(open_file, &QPushButton::clicked, this, [this] {
    const QString path = QFileDialog::getOpenFileName(this, tr("Open a study"), "resources/studies", tr("Studies (*.json)"));
    QString error;
    if (!path.isEmpty() && !openStudy(path, &error)) message_->setText(error);
  });
  connect(open_dir, &QPushButton::clicked, this, [this] {
    const QString dir = QFileDialog::getExistingDirectory(this, tr("Open a study's output directory"), "runs");
    QString error;
    if (!dir.isEmpty() && !openDirectory(dir, &error)) message_->setText(error);
  });
  connect(choose, &QPushButton::clicked, this, [this] {
    const QString parent = QFileDialog::getExistingDirectory(this, tr("Where the study's directory goes"), "runs");
    if (parent.isEmpty()) return;
    const QString name = QFileInfo(output_->text().trimmed()).fileName();
    setOutputDirectory(parent + "/" + (name.isEmpty() ? QStringLiteral("study") : name));
  });
  connect(analyze_, &QPushButton::clicked, this, [this] {
    QString error;
    if (!analyze(&error)) message_->setText(error);
  });
  connect(open_report, &QPushButton::clicked, this, [this] {
    const QString report = dir_ + "/report/report.html";
    if (QFileInfo::exists(report)) QDesktopServices::openUrl(QUrl::fromLocalFile(QFileInfo(report).absoluteFilePath()));
    else message_->setText(tr("No report yet: Analyse first"));
  });
  connect(run_, &QPushButton::clicked, this, [this] {
    QString error;
    if (!runStudy({}, &error)) message_->setText(error);
  });
  connect(resume_, &QPushButton::clicked, this, [this] {
    QString error;
    if (!resumeStudy(&error)) message_->setText(error);
  });
  connect(cancel_, &QPushButton::clicked, this, &ProtocolPanel::cancelStudy);
  connect(runner_, &StudyJobRunner::progress, this, &ProtocolPanel::onStudyProgress);
  connect(runner_, &StudyJobRunner::finished, this, &ProtocolPanel::onStudyFinished);
  connect(runner_, &StudyJobRunner::failed, this, [this](const QString& m) {
    message_->setText(tr("The study stopped: %1").arg(m));
    design_live_->clear();
    refresh();
    updateButtons();
    emit studyEnded(false);
  });
  connect(plots_, &QListWidget::currentTextChanged, this, &ProtocolPanel::showPlot);
  connect(session_, &QPushButton::clicked, this, &ProtocolPanel::requestSession);
  updateButtons();
}

void ProtocolPanel::setJobs(int jobs) { jobs_->setValue(jobs); }
void ProtocolPanel::setOutputDirectory(const QString& dir) { output_->setText(dir); }

bool ProtocolPanel::openStudy(const QString& path, QString* error) {
  if (runner_->running()) {
    if (error) *error = tr("A study is running: cancel it first");
    return false;
  }
  StudyLoad load = load_study(path.toStdString());
  if (!load.ok()) {
    if (error) *error = q(load.first_error());
    return false;
  }
  study_ = std::move(*load.study);
  study_file_ = path;
  dir_.clear();
  refresh_->stop();
  output_->setText(QStringLiteral("runs/") + file_safe(q(study_->study.name)));
  showStudy();
  return true;
}

bool ProtocolPanel::openDirectory(const QString& dir, QString* error) {
  if (runner_->running() && QDir(dir).absolutePath() != QDir(runner_->dir()).absolutePath()) {
    if (error) *error = tr("A study is running: cancel it first");
    return false;
  }
  auto loaded = load_study_snapshot(dir.toStdString());
  if (!loaded) {
    if (error) *error = q(loaded.error().message);
    return false;
  }
  study_ = std::move(*loaded);
  study_file_.clear();
  dir_ = dir;
  output_->setText(dir);
  showStudy();
  refresh_->start();
  return true;
}

void ProtocolPanel::showStudy() {
  const Study& s = study_->study;
  title_->setText(tr("<b>%1</b> — seed %2, %3 tasks, %4 methods, %5 runs per method, task and environment (%6)")
                      .arg(q(s.name)).arg(s.seed).arg(s.tasks.size()).arg(s.methods.size())
                      .arg(s.assessment.runs).arg(q([&] {
                        std::string e;
                        for (const std::string& env : s.assessment.environments) e += (e.empty() ? "" : ", ") + env;
                        return e;
                      }())));
  title_->setToolTip(q(s.description));
  designs_->setRowCount(0);
  int automatic = 0;
  for (const StudyTask& t : s.tasks) {
    for (const StudyMethod& m : s.methods) {
      const int row = designs_->rowCount();
      designs_->insertRow(row);
      QString source;
      if (m.automatic()) source = tr("%1 runs").arg(m.budget.count(t.key) ? m.budget.at(t.key) : 0);
      QString path;
      if (auto it = m.designs.find(t.key); it != m.designs.end()) path = q(it->second);
      if (!path.isEmpty()) source = QFileInfo(path).fileName();  // the whole path is the tool tip
      if (m.reused) source = tr("reused");
      automatic += m.automatic() && !m.reused;
      set_row(designs_, row, {q(m.name), q(t.key), q(m.kind), source});
      if (!path.isEmpty()) designs_->item(row, 3)->setToolTip(path);
    }
  }
  roles_->setRowCount(0);
  for (const StudyTask& t : s.tasks) {
    const int row = roles_->rowCount();
    roles_->insertRow(row);
    StudyRoles r;
    if (auto it = s.roles.find(t.key); it != s.roles.end()) r = it->second;
    set_row(roles_, row, {q(t.key), q(r.defined_by), q(r.u_human), q(r.c_human)});
  }
  session_->setEnabled(roles_->rowCount() > 0);
  runs_total_ = static_cast<int>(build_schedule(s).size());
  assessment_->setRange(0, std::max(1, runs_total_));
  assessment_->setValue(0);
  assessment_->setFormat(tr("assessment: %v / %m runs"));
  design_progress_->setRange(0, std::max(1, automatic));
  design_progress_->setValue(0);
  design_progress_->setFormat(automatic > 0 ? tr("designs: %v / %m") : tr("no automatic design"));
  design_live_->clear();
  message_->clear();
  plots_->clear();
  updateButtons();
  refresh();
}

void ProtocolPanel::refresh() {
  if (!study_ || dir_.isEmpty()) return;
  int done = 0;
  for (int row = 0; row < designs_->rowCount(); ++row) {
    const StudyMethod* m = study_->study.find_method(designs_->item(row, 0)->text().toStdString());
    if (!m || !m->automatic() || m->reused) continue;
    const QString d = dir_ + "/designs/" + q(method_slug(m->name)) + "-" + designs_->item(row, 1)->text();
    const QString status = design_status(d);
    designs_->item(row, 3)->setText(status);
    designs_->item(row, 3)->setToolTip(status);
    done += QFileInfo::exists(d + "/design.json");
  }
  if (!runner_->running()) design_progress_->setValue(std::min(done, design_progress_->maximum()));
  runs_recorded_ = csv_rows(dir_ + "/runs.csv");
  assessment_->setValue(std::min(runs_recorded_, runs_total_));
  const QDir report(dir_ + "/report");
  QStringList svgs = report.entryList({"*.svg"}, QDir::Files, QDir::Name);
  if (plots_->count() != svgs.size()) {
    plots_->clear();
    plots_->addItems(svgs);
    for (int k = 0; k < plots_->count(); ++k) plots_->item(k)->setToolTip(plots_->item(k)->text());
  }
  updateButtons();
}

bool ProtocolPanel::analyze(QString* error) {
  if (dir_.isEmpty()) {
    if (error) *error = tr("Open a study's output directory first");
    return false;
  }
  // as `automode study analyze DIR` does it
  const std::string dir = dir_.toStdString();
  std::vector<std::string> warnings;
  auto runs = read_study_runs(dir + "/runs.csv", &warnings);
  if (!runs) {
    if (error) *error = q(runs.error().message);
    return false;
  }
  auto info = read_study_info(dir + "/study.json");
  if (!info) {
    if (error) *error = q(info.error().message);
    return false;
  }
  AnalysisOptions options;
  options.methods = info->methods;
  options.tasks = info->tasks;
  auto analysis = analyze_study(std::move(*runs), options);
  if (!analysis) {
    if (error) *error = q(analysis.error().message);
    return false;
  }
  analysis->notes = warnings;
  auto written = views::write_study_report(*analysis, *info, dir + "/report", dir);
  if (!written) {
    if (error) *error = q(written.error().message);
    return false;
  }
  message_->setText(tr("Report written to %1/report (%2 files)").arg(dir_).arg(written->size()));
  refresh();
  if (plots_->count() > 0) plots_->setCurrentRow(0);
  return true;
}

bool ProtocolPanel::runStudy(const QString& out_dir, QString* error) {
  const QString out = out_dir.isEmpty() ? output_->text().trimmed() : out_dir;
  if (study_file_.isEmpty()) {
    if (error) *error = study_ ? tr("A study directory is open: Resume continues it") : tr("Open a study file first");
    return false;
  }
  if (out.isEmpty()) {
    if (error) *error = tr("Choose an output directory first");
    return false;
  }
  if (!runner_->start(study_file_, out, jobs_->value(), max_runs_)) {
    if (error) *error = runner_->lastError();
    return false;
  }
  output_->setText(out);
  dir_ = out;  // the tables follow the directory as the runner fills it
  studyBegan();
  return true;
}

bool ProtocolPanel::resumeStudy(QString* error) {
  if (dir_.isEmpty()) {
    if (error) *error = tr("Open a study's output directory first");
    return false;
  }
  if (!runner_->resume(dir_, jobs_->value(), max_runs_)) {
    if (error) *error = runner_->lastError();
    return false;
  }
  studyBegan();
  return true;
}

void ProtocolPanel::cancelStudy() {
  if (!runner_->running()) return;
  runner_->cancel();
  message_->setText(tr("Cancelling after the runs in flight…"));
  cancel_->setEnabled(false);
}

void ProtocolPanel::studyBegan() {
  message_->setText(tr("Running the study into %1…").arg(dir_));
  design_live_->setText(tr("loading the study…"));
  refresh_->start();
  updateButtons();
}

void ProtocolPanel::onStudyProgress(const StudyJobProgress& p) {
  if (p.phase == "design") {
    design_progress_->setRange(0, std::max(1, p.total));
    design_progress_->setValue(std::min(p.done, std::max(1, p.total)));
    if (p.has_design) {
      QString live = tr("%1: %2 / %3 simulations").arg(p.what).arg(p.design.runs_done).arg(p.design.budget);
      if (p.design.iteration > 0) live += tr(", iteration %1").arg(p.design.iteration);
      design_live_->setText(live);
    } else {
      design_live_->setText(tr("%1: done").arg(p.what));
      refresh();
    }
  } else {
    if (design_progress_->value() < design_progress_->maximum()) design_progress_->setValue(design_progress_->maximum());
    assessment_->setRange(0, std::max(1, p.total));
    assessment_->setValue(std::min(p.done, std::max(1, p.total)));
    runs_total_ = p.total;
    runs_recorded_ = p.done;
    design_live_->setText(p.what.isEmpty() ? tr("assessment: %1 of %2 runs recorded").arg(p.done).arg(p.total)
                                           : tr("assessment: %1").arg(p.what));
  }
}

void ProtocolPanel::onStudyFinished(const StudyRunSummary& s) {
  const QString dir = dir_;
  // the directory's own snapshot from now on: Resume and Analyse act on it
  QString error;
  if (!openDirectory(dir, &error)) {
    message_->setText(error);
    updateButtons();
    emit studyEnded(false);
    return;
  }
  const int recorded = s.runs_before + s.runs_recorded;
  if (s.complete()) {
    const bool analysed = analyze(&error);
    message_->setText(analysed ? tr("Study complete: %1 runs recorded (%2 in this session), %3 designs made; report in %4/report")
                                     .arg(recorded).arg(s.runs_recorded).arg(s.designs_made).arg(dir)
                               : tr("Study complete, but the analysis failed: %1").arg(error));
    design_live_->setText(tr("complete"));
  } else {
    message_->setText((s.cancelled ? tr("Cancelled: %1 of %2 runs recorded; Resume continues") : tr("Stopped: %1 of %2 runs recorded; Resume continues"))
                          .arg(recorded).arg(s.runs_total));
    design_live_->setText(s.cancelled ? tr("cancelled") : tr("stopped"));
  }
  updateButtons();
  emit studyEnded(s.complete());
}

void ProtocolPanel::updateButtons() {
  const bool busy = runner_->running();
  run_->setEnabled(!busy && !study_file_.isEmpty());
  resume_->setEnabled(!busy && !dir_.isEmpty() && study_file_.isEmpty());
  cancel_->setEnabled(busy);
  analyze_->setEnabled(!busy && !dir_.isEmpty() && QFileInfo::exists(dir_ + "/runs.csv"));
  output_->setEnabled(!busy && !study_file_.isEmpty());
  jobs_->setEnabled(!busy);
}

void ProtocolPanel::showPlot(const QString& file) {
  if (!file.isEmpty()) plot_view_->load(dir_ + "/report/" + file);
}

void ProtocolPanel::requestSession() {
  const int row = roles_->currentRow() >= 0 ? roles_->currentRow() : 0;
  if (!study_ || row >= roles_->rowCount()) return;
  QString designer = roles_->item(row, 3)->text();
  for (const StudyMethod& m : study_->study.methods)  // a non-expert C-Human designer named by the method
    if (m.kind == "c-human" && !m.designer.empty()) designer = q(m.designer);
  emit cHumanSessionRequested(roles_->item(row, 0)->text(), designer.isEmpty() ? tr("unnamed") : designer,
                              study_->study.human_seconds);
}

}  // namespace automode::studio
