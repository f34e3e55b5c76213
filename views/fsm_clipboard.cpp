#include "views/fsm_clipboard.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QMimeData>

#include <algorithm>

#include "core/fsm/fsm_reader.h"
#include "core/fsm/fsm_writer.h"
#include "views/fsm_layout.h"

namespace automode::views {

namespace {

// parameters as [[key, value], ...]: their order is part of a ModuleParams
QJsonArray params_json(const ModuleParams& params) {
  QJsonArray out;
  for (const auto& [key, value] : params.values) out.append(QJsonArray{QString::fromStdString(key), value});
  return out;
}

ModuleParams params_from(const QJsonValue& value) {
  ModuleParams params;
  for (const QJsonValue& pair : value.toArray()) {
    const QJsonArray kv = pair.toArray();
    if (kv.size() == 2) params.set(kv[0].toString().toStdString(), kv[1].toDouble());
  }
  return params;
}

std::optional<FsmClip> clip_from_json(const QByteArray& bytes, QString* error) {
  auto fail = [error](const QString& why) -> std::optional<FsmClip> {
    if (error) *error = why;
    return std::nullopt;
  };
  QJsonParseError parse;
  const QJsonDocument doc = QJsonDocument::fromJson(bytes, &parse);
  if (!doc.isObject()) return fail(QString("clipboard states: %1").arg(parse.errorString()));
  const QJsonObject root = doc.object();
  if (root["format"].toString() != kStatesFormat)
    return fail(QString("clipboard states: format '%1', expected '%2'").arg(root["format"].toString(), kStatesFormat));
  FsmClip clip;
  clip.source = root["source"].toString();
  const QJsonArray states = root["states"].toArray();
  for (const QJsonValue& v : states) {
    const QJsonObject s = v.toObject();
    PfsmState state{s["behaviour"].toInt(), params_from(s["params"]), {}};
    std::vector<FsmClip::Target> targets;
    for (const QJsonValue& ev : s["edges"].toArray()) {
      const QJsonObject e = ev.toObject();
      const bool to_copy = e.contains("copy");
      const int index = to_copy ? e["copy"].toInt() : e["state"].toInt();
      if (to_copy && (index < 0 || index >= states.size()))
        return fail(QString("clipboard states: a transition to copy %1 of %2").arg(index).arg(states.size()));
      state.edges.push_back(PfsmEdge{index, e["condition"].toInt(), params_from(e["params"])});
      targets.push_back({to_copy, index});
    }
    clip.states.push_back(std::move(state));
    clip.targets.push_back(std::move(targets));
    clip.positions.push_back(QPointF(s["x"].toDouble(), s["y"].toDouble()));
  }
  if (clip.states.empty()) return fail("clipboard states: no state");
  return clip;
}

}  // namespace

FsmClip copy_states(const Pfsm& fsm, const QVector<QPointF>& positions, QVector<int> indices, const QString& source) {
  std::sort(indices.begin(), indices.end());
  indices.erase(std::unique(indices.begin(), indices.end()), indices.end());
  FsmClip clip;
  clip.source = source;
  for (int i : indices) {
    if (i < 0 || i >= static_cast<int>(fsm.states.size())) continue;
    PfsmState state = fsm.states[i];
    std::vector<FsmClip::Target> targets;
    for (PfsmEdge& e : state.edges) {
      const int k = static_cast<int>(indices.indexOf(e.target));
      targets.push_back(k >= 0 ? FsmClip::Target{true, k} : FsmClip::Target{false, e.target});
      e.target = k >= 0 ? k : e.target;
    }
    clip.states.push_back(std::move(state));
    clip.targets.push_back(std::move(targets));
    clip.positions.push_back(i < positions.size() ? positions[i] : QPointF());
  }
  return clip;
}

Pfsm clip_fsm(const FsmClip& clip) {
  Pfsm fsm;
  for (size_t i = 0; i < clip.states.size(); ++i) {
    PfsmState state = clip.states[i];
    state.edges.clear();
    for (size_t j = 0; j < clip.states[i].edges.size(); ++j)
      if (clip.targets[i][j].to_copy) state.edges.push_back(clip.states[i].edges[j]);
    fsm.states.push_back(std::move(state));
  }
  return fsm;
}

QMimeData* clip_mime_data(const FsmClip& clip) {
  QJsonArray states;
  for (size_t i = 0; i < clip.states.size(); ++i) {
    const PfsmState& s = clip.states[i];
    QJsonArray edges;
    for (size_t j = 0; j < s.edges.size(); ++j) {
      QJsonObject e{{"condition", s.edges[j].condition}, {"params", params_json(s.edges[j].params)}};
      e[clip.targets[i][j].to_copy ? "copy" : "state"] = clip.targets[i][j].index;
      edges.append(e);
    }
    const QPointF p = clip.positions.value(static_cast<int>(i));
    states.append(QJsonObject{{"behaviour", s.behaviour}, {"params", params_json(s.params)}, {"x", p.x()},
                              {"y", p.y()}, {"edges", edges}});
  }
  const QJsonObject root{{"format", kStatesFormat}, {"source", clip.source}, {"states", states}};
  auto* data = new QMimeData;
  data->setData(kStatesMimeType, QJsonDocument(root).toJson(QJsonDocument::Compact));
  data->setText(QString::fromStdString(write_fsm(clip_fsm(clip))));
  return data;
}

std::optional<FsmClip> read_clip(const QMimeData* data, QString* error) {
  if (!data) {
    if (error) *error = "the clipboard is empty";
    return std::nullopt;
  }
  if (data->hasFormat(kStatesMimeType)) return clip_from_json(data->data(kStatesMimeType), error);
  const QString text = data->text().trimmed();
  if (text.isEmpty()) {
    if (error) *error = "the clipboard holds no states and no FSM string";
    return std::nullopt;
  }
  auto read = read_fsm(text.toStdString());
  if (!read) {
    if (error) *error = QString("the clipboard's text is not an FSM string: %1").arg(QString::fromStdString(read.error().message));
    return std::nullopt;
  }
  QVector<int> all;
  for (int i = 0; i < static_cast<int>(read->fsm.states.size()); ++i) all.push_back(i);
  return copy_states(read->fsm, layout_or_row(read->fsm), all, QString());
}

PastedStates paste_states(const FsmClip& clip, int state_count, bool same_document, QPointF offset) {
  PastedStates out;
  for (size_t i = 0; i < clip.states.size(); ++i) {
    PfsmState state = clip.states[i];
    state.edges.clear();
    for (size_t j = 0; j < clip.states[i].edges.size(); ++j) {
      PfsmEdge e = clip.states[i].edges[j];
      const FsmClip::Target t = clip.targets[i][j];
      if (t.to_copy) {
        e.target = state_count + t.index;
      } else if (same_document && t.index >= 0 && t.index < state_count) {
        e.target = t.index;
      } else {
        ++out.dropped;
        continue;
      }
      state.edges.push_back(std::move(e));
    }
    out.states.push_back(std::move(state));
    out.positions.push_back(clip.positions.value(static_cast<int>(i)) + offset);
  }
  return out;
}

}  // namespace automode::views
