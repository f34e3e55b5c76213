#include "views/fsm_file.h"

#include <QFile>
#include <QSaveFile>

#include <array>
#include <string>
#include <vector>

#include "experiments/records/fsm_file.h"
#include "views/fsm_layout.h"

namespace automode::views {

namespace {

bool fail(QString* error, const QString& message) {
  if (error) *error = message;
  return false;
}

}  // namespace

bool parse_fsm_file(const QByteArray& bytes, const QString& name, FsmFileContent* content, QString* error) {
  // the one .fsm reader (experiments/records/fsm_file.h); the studio adds the automatic layout
  auto file = parse_fsm_file_text(std::string_view(bytes.constData(), static_cast<size_t>(bytes.size())), name.toStdString());
  if (!file) return fail(error, QString::fromStdString(file.error().message));
  FsmFileContent result;
  result.fsm = std::move(file->fsm);
  result.positions_from_file = file->has_layout;
  for (const auto& p : file->layout) result.positions.push_back(QPointF(p[0], p[1]));
  if (!result.positions_from_file) result.positions = layout_or_row(result.fsm);
  *content = std::move(result);
  return true;
}

bool load_fsm_file(const QString& path, FsmFileContent* content, QString* error) {
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly)) return fail(error, QString("%1: cannot open (%2)").arg(path, file.errorString()));
  return parse_fsm_file(file.readAll(), path, content, error);
}

QByteArray fsm_file_json(const Pfsm& fsm, const QVector<QPointF>& positions) {
  std::vector<std::array<double, 2>> layout;
  for (const QPointF& p : positions) layout.push_back({p.x(), p.y()});
  return QByteArray::fromStdString(fsm_file_text(fsm, layout));
}

bool save_fsm_file(const QString& path, const Pfsm& fsm, const QVector<QPointF>& positions, QString* error) {
  if (fsm.states.empty()) return fail(error, QString("%1: nothing to save, the FSM has no state").arg(path));
  if (positions.size() != static_cast<int>(fsm.states.size()))
    return fail(error, QString("%1: %2 positions for %3 states").arg(path).arg(positions.size()).arg(fsm.states.size()));
  // QSaveFile writes a temporary file next to path and renames it over path on commit
  QSaveFile file(path);
  if (!file.open(QIODevice::WriteOnly)) return fail(error, QString("%1: cannot write (%2)").arg(path, file.errorString()));
  const QByteArray bytes = fsm_file_json(fsm, positions);
  if (file.write(bytes) != bytes.size() || !file.commit())
    return fail(error, QString("%1: cannot write (%2)").arg(path, file.errorString()));
  return true;
}

}  // namespace automode::views
