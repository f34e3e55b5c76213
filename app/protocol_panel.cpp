#include "app/protocol_panel.h"

#include <QDesktopServices>
#include <QDir>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QListWidget>
#include <QProgressBar>
#include <QPushButton>
#include <QSplitter>
#include <QSvgWidget>
#include <QTableWidget>
#include <QTimer>
#include <QUrl>
#include <QVBoxLayout>

#include "core/protocol/run_schedule.h"
#include "core/protocol/study_analysis.h"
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

void set_row(QTableWidget* t, int row, const QStringList& cells) {
  for (int c = 0; c < cells.size(); ++c) t->setItem(row, c, new QTableWidgetItem(cells[c]));
}

}  // namespace

ProtocolPanel::ProtocolPanel(QWidget* parent) : QWidget(parent) {
  auto* open_file = new QPushButton(tr("Open study…"));
  auto* open_dir = new QPushButton(tr("Open study directory…"));
  analyze_ = new QPushButton(tr("Analyse"));
  auto* open_report = new QPushButton(tr("Open report.html"));
  title_ = new QLabel(tr("No study open"));
  title_->setWordWrap(true);
  message_ = new QLabel;
  message_->setWordWrap(true);
  designs_ = new QTableWidget(0, 4);
  designs_->setHorizontalHeaderLabels({tr("Method"), tr("Task"), tr("Kind"), tr("Design")});
  designs_->horizontalHeader()->setStretchLastSection(true);
  designs_->verticalHeader()->setVisible(false);
  designs_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  roles_ = new QTableWidget(0, 4);
  roles_->setHorizontalHeaderLabels({tr("Task"), tr("Defined by"), tr("U-Human"), tr("C-Human")});
  roles_->horizontalHeader()->setStretchLastSection(true);
  roles_->verticalHeader()->setVisible(false);
  roles_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  roles_->setSelectionBehavior(QAbstractItemView::SelectRows);
  session_ = new QPushButton(tr("C-Human session for the selected role"));
  assessment_ = new QProgressBar;
  assessment_->setFormat(tr("assessment: %v / %m runs"));
  plots_ = new QListWidget;
  plot_view_ = new QSvgWidget;
  plot_view_->setMinimumSize(240, 160);

  auto* buttons = new QHBoxLayout;
  for (QPushButton* b : {open_file, open_dir, analyze_, open_report}) buttons->addWidget(b);
  auto* left = new QVBoxLayout;
  left->addLayout(buttons);
  left->addWidget(title_);
  left->addWidget(designs_, 2);
  left->addWidget(assessment_);
  left->addWidget(roles_, 1);
  left->addWidget(session_);
  left->addWidget(message_);
  auto* right = new QVBoxLayout;
  right->addWidget(plots_, 1);
  right->addWidget(plot_view_, 3);
  auto* layout = new QHBoxLayout(this);
  layout->addLayout(left, 3);
  layout->addLayout(right, 2);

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
  connect(analyze_, &QPushButton::clicked, this, [this] {
    QString error;
    if (!analyze(&error)) message_->setText(error);
  });
  connect(open_report, &QPushButton::clicked, this, [this] {
    const QString report = dir_ + "/report/report.html";
    if (QFileInfo::exists(report)) QDesktopServices::openUrl(QUrl::fromLocalFile(QFileInfo(report).absoluteFilePath()));
    else message_->setText(tr("No report yet: Analyse first"));
  });
  connect(plots_, &QListWidget::currentTextChanged, this, &ProtocolPanel::showPlot);
  connect(session_, &QPushButton::clicked, this, &ProtocolPanel::requestSession);
  analyze_->setEnabled(false);
  session_->setEnabled(false);
}

bool ProtocolPanel::openStudy(const QString& path, QString* error) {
  StudyLoad load = load_study(path.toStdString(), StudyCheckPurpose::Check);
  if (!load.ok()) {
    if (error) *error = q(load.first_error());
    return false;
  }
  study_ = std::move(*load.study);
  dir_.clear();
  refresh_->stop();
  showStudy();
  return true;
}

bool ProtocolPanel::openDirectory(const QString& dir, QString* error) {
  auto loaded = load_study_snapshot(dir.toStdString());
  if (!loaded) {
    if (error) *error = q(loaded.error().message);
    return false;
  }
  study_ = std::move(*loaded);
  dir_ = dir;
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
  designs_->setRowCount(0);
  for (const StudyTask& t : s.tasks) {
    for (const StudyMethod& m : s.methods) {
      const int row = designs_->rowCount();
      designs_->insertRow(row);
      QString source;
      if (m.automatic()) source = tr("%1 runs").arg(m.budget.count(t.key) ? m.budget.at(t.key) : 0);
      if (auto it = m.designs.find(t.key); it != m.designs.end()) source = q(it->second);
      if (m.reused) source = tr("reused");
      set_row(designs_, row, {q(m.name), q(t.key), q(m.kind), source});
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
  analyze_->setEnabled(!dir_.isEmpty());
  message_->clear();
  plots_->clear();
  refresh();
}

void ProtocolPanel::refresh() {
  if (!study_ || dir_.isEmpty()) return;
  for (int row = 0; row < designs_->rowCount(); ++row) {
    const StudyMethod* m = study_->study.find_method(designs_->item(row, 0)->text().toStdString());
    if (!m || !m->automatic() || m->reused) continue;
    const QString d = dir_ + "/designs/" + q(method_slug(m->name)) + "-" + designs_->item(row, 1)->text();
    designs_->item(row, 3)->setText(design_status(d));
  }
  runs_recorded_ = csv_rows(dir_ + "/runs.csv");
  assessment_->setValue(std::min(runs_recorded_, runs_total_));
  const QDir report(dir_ + "/report");
  QStringList svgs = report.entryList({"*.svg"}, QDir::Files, QDir::Name);
  if (plots_->count() != svgs.size()) {
    plots_->clear();
    plots_->addItems(svgs);
  }
}

bool ProtocolPanel::analyze(QString* error) {
  if (dir_.isEmpty()) {
    if (error) *error = tr("Open a study's output directory first");
    return false;
  }
  const std::string dir = dir_.toStdString();
  auto runs = read_study_runs(dir + "/runs.csv");
  if (!runs) {
    if (error) *error = q(runs.error().message);
    return false;
  }
  auto info = read_study_info(dir + "/study.json");
  auto analysis = analyze_study(std::move(*runs));
  if (!analysis || !info) {
    if (error) *error = q(!analysis ? analysis.error().message : info.error().message);
    return false;
  }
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
