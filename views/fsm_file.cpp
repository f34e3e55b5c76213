#include "views/fsm_file.h"

#include <QFile>
#include <QSaveFile>

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

#include "core/fsm/fsm_reader.h"
#include "core/fsm/fsm_writer.h"
#include "core/util/json_document.h"
#include "views/fsm_layout.h"

namespace automode::views {

namespace {

bool fail(QString* error, const QString& message) {
  if (error) *error = message;
  return false;
}

bool read_string(const std::string& text, const QString& where, FsmFileContent* content, QString* error) {
  auto read = read_fsm(text);
  if (!read) return fail(error, where + ": " + QString::fromStdString(read.error().message));
  content->fsm = std::move(read->fsm);
  return true;
}

bool parse_layout(const nlohmann::json& layout, const QString& name, FsmFileContent* content, QString* error) {
  const size_t states = content->fsm.states.size();
  if (!layout.is_array())
    return fail(error, QString("%1: \"layout\" must be an array of [x, y] pairs, one per state").arg(name));
  if (layout.size() != states)
    return fail(error, QString("%1: \"layout\" has %2 entries, expected %3 (one [x, y] per state)")
                           .arg(name)
                           .arg(layout.size())
                           .arg(states));
  for (size_t i = 0; i < layout.size(); ++i) {
    const auto& p = layout[i];
    if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number() ||
        !std::isfinite(p[0].get<double>()) || !std::isfinite(p[1].get<double>()))
      return fail(error, QString("%1: \"layout\" entry %2 must be [x, y] with two finite numbers, got %3")
                             .arg(name)
                             .arg(i)
                             .arg(QString::fromStdString(p.dump())));
    content->positions.push_back(QPointF(p[0].get<double>(), p[1].get<double>()));
  }
  content->positions_from_file = true;
  return true;
}

bool parse_json(const QByteArray& bytes, const QString& name, FsmFileContent* content, QString* error) {
  // the one JSON reader: line and column, 1e999 and deep nesting refused (issue 14, F1, F2)
  auto parsed = parse_json_document(std::string_view(bytes.constData(), static_cast<size_t>(bytes.size())), name.toStdString());
  if (!parsed) return fail(error, QString::fromStdString(parsed.error().message));
  const nlohmann::json& doc = *parsed;
  if (!doc.is_object()) return fail(error, QString("%1: expected a JSON object with \"fsm\" and \"layout\"").arg(name));
  if (auto f = doc.find("format"); f != doc.end()) {
    if (!f->is_string() || f->get<std::string>() != kFsmFileFormat)
      return fail(error, QString("%1: \"format\" is %2, expected \"%3\"")
                             .arg(name, QString::fromStdString(f->dump()), kFsmFileFormat));
  }
  auto fsm = doc.find("fsm");
  if (fsm == doc.end()) return fail(error, QString("%1: missing \"fsm\" (the FSM string)").arg(name));
  if (!fsm->is_string())
    return fail(error, QString("%1: \"fsm\" must be a string, got %2").arg(name, QString::fromStdString(fsm->dump())));
  if (!read_string(fsm->get<std::string>(), name + ": \"fsm\"", content, error)) return false;
  if (auto layout = doc.find("layout"); layout != doc.end() && !layout->is_null())
    return parse_layout(*layout, name, content, error);
  return true;
}

}  // namespace

bool parse_fsm_file(const QByteArray& bytes, const QString& name, FsmFileContent* content, QString* error) {
  FsmFileContent result;
  const QByteArray trimmed = bytes.trimmed();
  if (trimmed.isEmpty())
    return fail(error, QString("%1: empty file, expected a .fsm JSON document or an FSM string").arg(name));
  const bool ok = trimmed.startsWith('{') ? parse_json(bytes, name, &result, error)
                                          : read_string(trimmed.toStdString(), name, &result, error);
  if (!ok) return false;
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
  nlohmann::ordered_json doc;
  doc["format"] = kFsmFileFormat;
  doc["fsm"] = write_fsm(fsm);
  nlohmann::ordered_json layout = nlohmann::ordered_json::array();
  for (const QPointF& p : positions) layout.push_back({p.x(), p.y()});
  doc["layout"] = layout;
  return QByteArray::fromStdString(doc.dump(2) + "\n");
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
