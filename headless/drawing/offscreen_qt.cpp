#include "headless/drawing/offscreen_qt.h"

#include <QByteArray>
#include <QGuiApplication>
#include <QString>
#include <cstdio>

namespace automode::cli {

namespace {
// Qt's note about a missing XDG_RUNTIME_DIR says nothing to a CLI user; everything else passes
void quiet_qt_messages(QtMsgType type, const QMessageLogContext&, const QString& message) {
  if (type != QtFatalMsg && message.startsWith(QStringLiteral("QStandardPaths:"))) return;
  std::fprintf(stderr, "%s\n", qPrintable(message));
}
}  // namespace

std::unique_ptr<QGuiApplication> start_offscreen_qt() {
  if (!qEnvironmentVariableIsSet("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", QByteArrayLiteral("offscreen"));
  qInstallMessageHandler(quiet_qt_messages);
  static int argc = 1;
  static char name[] = "automode";
  static char* argv[] = {name, nullptr};
  return std::make_unique<QGuiApplication>(argc, argv);
}

}  // namespace automode::cli
