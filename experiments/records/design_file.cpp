#include "experiments/records/design_file.h"

#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/design/evostick.h"
#include "core/design/run_request.h"
#include "core/fsm/fsm_reader.h"
#include "core/fsm/fsm_writer.h"
#include "core/util/json_document.h"
#include "core/util/message_text.h"
#include "core/util/number_format.h"
#include "core/util/text_file.h"
#include "experiments/records/fsm_file.h"
#include "experiments/records/session_record.h"

namespace automode {

namespace {

using json = nlohmann::json;

Expected<DesignFile> with_text(DesignFile f, const std::string& text, const std::string& where) {
  auto canonical = canonical_design_text(text);
  if (!canonical) return Error{where + ": " + canonical.error().message};
  f.text = *canonical;
  return f;
}

// the submitted FSM of a C-Human session record, read by the record's own reader
Expected<DesignFile> read_session(const std::string& content, const std::string& path) {
  auto record = SessionRecord::parse(content, path);
  if (!record) return record.error();
  if (!record->submitted)
    return Error{path + ": the session has no \"submit\" line: the design was never submitted (finish the session in the studio)"};
  DesignFile f;
  f.kind = "session";
  f.task = record->task_id;
  f.designer = record->designer;
  f.budget_s = record->budget_s;
  f.elapsed_s = record->submitted_t;
  f.over_budget = record->over_budget;
  if (f.over_budget) f.warnings.push_back(path + ": the design was submitted after the session's budget");
  return with_text(std::move(f), record->submitted_fsm, path + ": submitted FSM");
}

}  // namespace

Expected<std::string> canonical_design_text(const std::string& text) {
  if (text.rfind(kWeightsPrefix, 0) == 0) {
    std::istringstream in(text.substr(kWeightsPrefix.size()));
    EvoWeights w{};
    int count = 0;
    for (std::string token; in >> token;) {
      auto v = parse_real(token);
      if (!v || *v < -kEvoWeightLimit || *v > kEvoWeightLimit)
        return Error{"weight " + std::to_string(count + 1) + " '" + message_excerpt(token) + "': expected a number in [-5, 5]"};
      if (count >= kEvoWeights) return Error{"expected 50 weights, got more"};
      w[count++] = *v;
    }
    if (count != kEvoWeights) return Error{"expected 50 weights, got " + std::to_string(count)};
    return weights_design(w);
  }
  auto fsm = read_fsm(text);
  if (!fsm) return fsm.error();
  return write_fsm(fsm->fsm);
}

Expected<DesignFile> parse_design_file(const std::string& content, const std::string& path) {
  if (std::filesystem::path(path).extension() == ".jsonl") return read_session(content, path);
  size_t first = content.find_first_not_of(" \t\r\n");
  if (first != std::string::npos && content[first] == '{') {
    const json j = parse_json_or_discarded(content);
    if (j.is_discarded() || !j.is_object()) return Error{path + ": malformed JSON: expected an .fsm file or a design.json"};
    std::string format = json_value_or(j, "format", "");
    // a file without "format" (written by hand, or by a script) is known by its keys
    if (!j.contains("format")) format = j.contains("best") ? kDesignFormat : j.contains("fsm") ? kFsmFileFormat : "";
    DesignFile f;
    if (format == kFsmFileFormat) {  // read as the studio reads it
      auto file = parse_fsm_file_text(content, path);
      if (!file) return file.error();
      f.kind = "fsm";
      f.text = write_fsm(file->fsm);
      return f;
    }
    if (format == kDesignFormat) {
      f.kind = "design";
      f.task = json_value_or(j, "task", "");
      if (j.contains("task_file") && j["task_file"].is_object()) f.task_text = j["task_file"].dump();
      const json best = json_value_or(j, "best", json::object());
      if (best.contains("mean_cost") && best["mean_cost"].is_number()) {
        f.mean_cost = best["mean_cost"].get<double>();
        f.has_mean_cost = true;
      }
      if (best.contains("fsm") && best["fsm"].is_string()) return with_text(std::move(f), best["fsm"].get<std::string>(), path + ": best.fsm");
      if (best.contains("weights") && best["weights"].is_array()) {
        std::string text(kWeightsPrefix);
        for (size_t i = 0; i < best["weights"].size(); ++i) {
          const json& w = best["weights"][i];
          if (!w.is_number()) return Error{path + ": best.weights[" + std::to_string(i) + "]: expected a number"};
          text += (i ? " " : "") + format_shortest(w.get<double>());
        }
        return with_text(std::move(f), text, path + ": best.weights");
      }
      return Error{path + ": best: expected \"fsm\" or \"weights\""};
    }
    return Error{path + ": format: expected \"" + std::string(kFsmFileFormat) + "\" or \"" + kDesignFormat + "\", got \"" + message_excerpt(format) + "\""};
  }
  DesignFile f;
  f.kind = "text";
  return with_text(std::move(f), content, path);
}

Expected<DesignFile> load_design_file(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return Error{path + ": missing design file"};
  auto content = read_text_file(path, path + ": cannot read the design file");
  if (!content) return content.error();
  return parse_design_file(*content, path);
}

}  // namespace automode
