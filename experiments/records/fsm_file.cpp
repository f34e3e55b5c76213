#include "experiments/records/fsm_file.h"

#include <cmath>
#include <nlohmann/json.hpp>

#include "core/fsm/fsm_reader.h"
#include "core/fsm/fsm_writer.h"
#include "core/util/json_document.h"
#include "core/util/message_text.h"

namespace automode {

namespace {

Expected<Pfsm> read_string(const std::string& text, const std::string& where) {
  auto read = read_fsm(text);
  if (!read) return Error{where + ": " + read.error().message};
  return std::move(read->fsm);
}

Expected<bool> read_layout(const nlohmann::json& layout, const std::string& name, FsmFile& file) {
  const size_t states = file.fsm.states.size();
  if (!layout.is_array()) return Error{name + ": \"layout\" must be an array of [x, y] pairs, one per state"};
  if (layout.size() != states)
    return Error{name + ": \"layout\" has " + std::to_string(layout.size()) + " entries, expected " + std::to_string(states) +
                 " (one [x, y] per state)"};
  for (size_t i = 0; i < layout.size(); ++i) {
    const auto& p = layout[i];
    if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number() || !std::isfinite(p[0].get<double>()) ||
        !std::isfinite(p[1].get<double>()))
      return Error{name + ": \"layout\" entry " + std::to_string(i) + " must be [x, y] with two finite numbers, got " +
                   message_excerpt(p.dump())};
    file.layout.push_back({p[0].get<double>(), p[1].get<double>()});
  }
  file.has_layout = true;
  return true;
}

Expected<FsmFile> read_document(std::string_view content, const std::string& name) {
  // the one JSON reader: line and column, 1e999 and deep nesting refused (issue 14, F1, F2)
  auto parsed = parse_json_document(content, name);
  if (!parsed) return parsed.error();
  const nlohmann::json& doc = *parsed;
  if (!doc.is_object()) return Error{name + ": expected a JSON object with \"fsm\" and \"layout\""};
  if (auto f = doc.find("format"); f != doc.end() && (!f->is_string() || f->get<std::string>() != kFsmFileFormat))
    return Error{name + ": \"format\" is " + message_excerpt(f->dump()) + ", expected \"" + kFsmFileFormat + "\""};
  auto fsm = doc.find("fsm");
  if (fsm == doc.end()) return Error{name + ": missing \"fsm\" (the FSM string)"};
  if (!fsm->is_string()) return Error{name + ": \"fsm\" must be a string, got " + message_excerpt(fsm->dump())};
  FsmFile file;
  auto read = read_string(fsm->get<std::string>(), name + ": \"fsm\"");
  if (!read) return read.error();
  file.fsm = std::move(*read);
  if (auto layout = doc.find("layout"); layout != doc.end() && !layout->is_null()) {
    auto ok = read_layout(*layout, name, file);
    if (!ok) return ok.error();
  }
  return file;
}

}  // namespace

Expected<FsmFile> parse_fsm_file_text(std::string_view content, const std::string& name) {
  const size_t first = content.find_first_not_of(" \t\r\n");
  if (first == std::string_view::npos) return Error{name + ": empty file, expected a .fsm JSON document or an FSM string"};
  if (content[first] == '{') return read_document(content, name);
  const size_t last = content.find_last_not_of(" \t\r\n");
  auto read = read_string(std::string(content.substr(first, last - first + 1)), name);
  if (!read) return read.error();
  FsmFile file;
  file.fsm = std::move(*read);
  return file;
}

std::string fsm_file_text(const Pfsm& fsm, const std::vector<std::array<double, 2>>& layout) {
  nlohmann::ordered_json doc;
  doc["format"] = kFsmFileFormat;
  doc["fsm"] = write_fsm(fsm);
  nlohmann::ordered_json positions = nlohmann::ordered_json::array();
  for (const auto& p : layout) positions.push_back({p[0], p[1]});
  doc["layout"] = positions;
  return doc.dump(2) + "\n";
}

}  // namespace automode
