#pragma once
/// Copy and paste of PFSM states between editors, also between two studio windows: the system
/// clipboard carries kStatesMimeType (JSON: the states, their positions, every outgoing transition
/// and the id of the document copied from) and, as text, the copied states as an AutoMoDe FSM
/// string (the transitions between them), which the studio's text pane or AutoMoDe reads.
///
/// Transitions: one between two copied states goes, pasted, between the two copies. One to a state
/// that was not copied is kept when pasting into the document it was copied from (it still points
/// at that state, as a duplicate does) and dropped elsewhere, where that state is not the same.
#include <QPointF>
#include <QString>
#include <QVector>

#include <optional>
#include <vector>

#include "core/fsm/pfsm.h"

class QMimeData;

namespace automode::views {

inline constexpr char kStatesMimeType[] = "application/x-automode-states";
inline constexpr char kStatesFormat[] = "automode-studio-states/1";

/// States cut out of an FSM. A transition's target is an index into `states` when `to_copy` is
/// true for it, else the index of a state of the document `source` that was not copied.
struct FsmClip {
  struct Target {
    bool to_copy = true;
    int index = 0;
    bool operator==(const Target&) const = default;
  };
  std::vector<PfsmState> states;
  std::vector<std::vector<Target>> targets;  ///< [state][edge]
  QVector<QPointF> positions;
  QString source;  ///< FsmDocument::id() of the document copied from; empty for a pasted string
  bool operator==(const FsmClip&) const = default;
};

/// The states `indices` of fsm (positions one per state of fsm) with all their outgoing transitions.
FsmClip copy_states(const Pfsm& fsm, const QVector<QPointF>& positions, QVector<int> indices, const QString& source);

/// The clip's states with only the transitions between them, as an FSM (its canonical string is the text form).
Pfsm clip_fsm(const FsmClip& clip);

/// Clipboard data: kStatesMimeType and the text form.
QMimeData* clip_mime_data(const FsmClip& clip);

/// The clip in data: kStatesMimeType, else text that reads as an FSM string (its states laid out
/// by Graphviz). nullopt with *error when data holds neither.
std::optional<FsmClip> read_clip(const QMimeData* data, QString* error = nullptr);

/// What pasting clip into a document of state_count states adds: the states with targets of the
/// result (copies after the document's states), their positions moved by offset, and how many
/// transitions were dropped (to a state that was not copied, pasted into another document or
/// pointing past its states). same_document: the document is clip.source.
struct PastedStates {
  std::vector<PfsmState> states;
  QVector<QPointF> positions;
  int dropped = 0;
};
PastedStates paste_states(const FsmClip& clip, int state_count, bool same_document, QPointF offset);

}  // namespace automode::views
