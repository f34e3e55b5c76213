#pragma once
/// The studio's .fsm files as the editor uses them: Qt's points and files around the one reader and
/// writer (experiments/records/fsm_file.h), with an automatic layout when the file has none.
#include <QPointF>
#include <QString>
#include <QVector>

#include "core/fsm/pfsm.h"

namespace automode::views {

/// What a .fsm file holds; positions are laid out automatically when the file has none.
struct FsmFileContent {
  Pfsm fsm;
  QVector<QPointF> positions;  ///< one per state
  bool positions_from_file = false;
};

/// Reads path: a JSON document when its first non-blank character is '{', else an AutoMoDe or
/// paper-dialect FSM string. On failure returns false and *error names the file and what was
/// expected (JSON syntax error with its byte position, missing "fsm", layout of the wrong
/// length, the reader's message with its token).
bool load_fsm_file(const QString& path, FsmFileContent* content, QString* error);

/// Parses the bytes of a .fsm file; `name` is used in messages.
bool parse_fsm_file(const QByteArray& bytes, const QString& name, FsmFileContent* content, QString* error);

/// The JSON text of a .fsm file.
QByteArray fsm_file_json(const Pfsm& fsm, const QVector<QPointF>& positions);

/// Writes the file atomically (a temporary file renamed over path); refuses an FSM without states.
bool save_fsm_file(const QString& path, const Pfsm& fsm, const QVector<QPointF>& positions, QString* error);

}  // namespace automode::views
