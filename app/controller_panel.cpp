#include "app/controller_panel.h"

#include <QDateTime>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QJsonDocument>
#include <QLabel>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QVBoxLayout>

#include "simulation/design.h"

namespace automode::studio {

namespace {
QString now() { return QDateTime::currentDateTimeUtc().toString(Qt::ISODate); }
}  // namespace

ControllerPanel::ControllerPanel(QWidget* parent) : QWidget(parent) {
  path_ = new QLineEdit;
  path_->setPlaceholderText(tr("controller project (from `automode controller new NAME`) or a .so"));
  auto* browse = new QPushButton(tr("Project…"));
  build_ = new QPushButton(tr("Build && play"));
  play_ = new QPushButton(tr("Play"));
  status_ = new QLabel;
  status_->setWordWrap(true);
  output_ = new QPlainTextEdit;
  output_->setReadOnly(true);
  output_->setMaximumBlockCount(2000);
  auto* row = new QHBoxLayout;
  row->addWidget(path_, 1);
  row->addWidget(browse);
  row->addWidget(build_);
  row->addWidget(play_);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(row);
  layout->addWidget(status_);
  layout->addWidget(output_, 1);

  connect(browse, &QPushButton::clicked, this, [this] {
    const QString dir = QFileDialog::getExistingDirectory(this, tr("Controller project"), path_->text());
    if (!dir.isEmpty()) setProject(dir);
  });
  connect(build_, &QPushButton::clicked, this, &ControllerPanel::build);
  connect(play_, &QPushButton::clicked, this, &ControllerPanel::play);
  process_.setProcessChannelMode(QProcess::MergedChannels);
  connect(&process_, &QProcess::readyRead, this,
          [this] { output_->appendPlainText(QString::fromLocal8Bit(process_.readAll()).trimmed()); });
  connect(&process_, &QProcess::finished, this, &ControllerPanel::onStepFinished);
  connect(&process_, &QProcess::errorOccurred, this, [this](QProcess::ProcessError e) {
    if (e != QProcess::FailedToStart) return;
    append(tr("build could not start: %1").arg(process_.errorString()));
    pending_.clear();
    build_->setEnabled(true);
    emit buildFinished(false);
  });
}

ControllerPanel::~ControllerPanel() {
  if (building()) {
    process_.kill();
    process_.waitForFinished(2000);
  }
}

void ControllerPanel::setProject(const QString& path) {
  // a project's own build/libX.so stands for the project, so that Build & play can rebuild it
  const QFileInfo info(path);
  const QDir dir = info.dir();
  if (info.isFile() && dir.dirName() == "build" && QFileInfo(dir.filePath("../CMakeLists.txt")).isFile()) {
    path_->setText(QDir::cleanPath(dir.absoluteFilePath("..")));
    return;
  }
  path_->setText(path);
}

void ControllerPanel::logEvent(QJsonObject event) {
  // the project's log.jsonl, the file its run.sh appends to: every build and run of the session
  if (!QFileInfo(project()).isDir()) return;
  event.insert("time", now());
  event.insert("source", "studio");
  QFile file(QDir(project()).filePath("log.jsonl"));
  if (!file.open(QIODevice::Append)) return;
  file.write(QJsonDocument(event).toJson(QJsonDocument::Compact) + "\n");
  file.flush();
}

QString ControllerPanel::project() const { return path_->text().trimmed(); }

QString ControllerPanel::library() const {
  const QFileInfo info(project());
  if (info.isFile()) return info.absoluteFilePath();
  const QDir build(QDir(project()).filePath("build"));
  const QStringList libs = build.entryList({"lib*.so"}, QDir::Files, QDir::Time);
  return libs.isEmpty() ? QString() : build.absoluteFilePath(libs.first());
}

void ControllerPanel::append(const QString& line) {
  log_ << now() + "  " + line;
  status_->setText(line);
  output_->appendPlainText("== " + line);
}

bool ControllerPanel::build() {
  const QString dir = project();
  if (building()) return false;
  if (!QFileInfo(QDir(dir).filePath("CMakeLists.txt")).isFile()) {
    append(tr("%1: no CMakeLists.txt: expected a project made by `automode controller new NAME`").arg(dir));
    return false;
  }
  build_->setEnabled(false);
  output_->clear();
  clock_.start();
  const QString build_dir = QDir(dir).filePath("build");
  pending_ = {"--build", build_dir};
  if (QFileInfo(QDir(build_dir).filePath("CMakeCache.txt")).isFile()) {
    startStep(pending_);
    pending_.clear();
  } else {
    // this studio's header unless the environment names another (the project may still override it)
    QStringList configure{"-S", dir, "-B", build_dir};
    if (qEnvironmentVariableIsEmpty("AUTOMODE_SDK_DIR")) configure << "-DAUTOMODE_SDK_DIR=" AUTOMODE_SDK_SOURCE_DIR;
    startStep(configure);
  }
  return true;
}

void ControllerPanel::startStep(const QStringList& arguments) {
  output_->appendPlainText("$ cmake " + arguments.join(' '));
  process_.start("cmake", arguments);
}

void ControllerPanel::onStepFinished(int exit_code, QProcess::ExitStatus status) {
  const bool ok = status == QProcess::NormalExit && exit_code == 0;
  if (ok && !pending_.isEmpty()) {  // configured: now build
    const QStringList next = pending_;
    pending_.clear();
    startStep(next);
    return;
  }
  pending_.clear();
  build_->setEnabled(true);
  const double seconds = clock_.elapsed() / 1000.0;
  if (!ok) {
    append(tr("build failed after %1 s (exit %2): see the output below").arg(seconds, 0, 'f', 1).arg(exit_code));
    logEvent({{"event", "build"}, {"ok", false}, {"seconds", seconds}});
    emit buildFinished(false);
    return;
  }
  append(tr("built %1 in %2 s").arg(QFileInfo(library()).fileName()).arg(seconds, 0, 'f', 1));
  logEvent({{"event", "build"}, {"ok", true}, {"seconds", seconds}});
  emit buildFinished(true);
  play();
}

bool ControllerPanel::play() {
  const QString lib = library();
  if (lib.isEmpty()) {
    append(tr("%1: no library yet: build the project first").arg(project()));
    return false;
  }
  append(tr("playing %1").arg(lib));
  emit designRequested(QString::fromUtf8(kControllerPrefix.data(), kControllerPrefix.size()) + lib);
  return true;
}

void ControllerPanel::recordRun(quint64 seed, double score) {
  append(tr("run on seed %1 finished: F = %2").arg(seed).arg(score, 0, 'g', 6));
  logEvent({{"event", "run"}, {"library", library()}, {"seed", static_cast<qint64>(seed)}, {"score", score}});
}

void ControllerPanel::recordFailure(const QString& message) {
  append(tr("run stopped: %1").arg(message));
  logEvent({{"event", "run_failed"}, {"library", library()}, {"message", message}});
}

}  // namespace automode::studio
