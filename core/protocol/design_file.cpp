#include "core/protocol/design_file.h"

#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/design/evostick.h"
#include "core/design/run_request.h"
#include "core/fsm/fsm_reader.h"
#include "core/fsm/fsm_writer.h"
#include "core/util/json_document.h"
#include "core/util/number_format.h"

namespace automode {

namespace {

using json = nlohmann::json;

constexpr const char* kSessionFormat = "automode-studio-session/1";
constexpr const char* kFsmFormat = "automode-studio-fsm/1";
constexpr const char* kDesignFormat = "automode-studio-design/1";

Expected<DesignFile> with_text(DesignFile f, const std::string& text, const std::string& where) {
  auto canonical = canonical_design_text(text);
  if (!canonical) return Error{where + ": " + canonical.error().message};
  f.text = *canonical;
  return f;
}

// the submitted FSM of a C-Human session record; a torn last line is ignored as the studio does
Expected<DesignFile> read_session(const std::string& content, const std::string& path) {
  DesignFile f;
  f.kind = "session";
  size_t pos = 0;
  int line_no = 0;
  bool submitted = false;
  std::string fsm;
  while (pos < content.size()) {
    const size_t nl = content.find('\n', pos);
    if (nl == std::string::npos) break;  // torn: the studio was killed while writing it
    const std::string line = content.substr(pos, nl - pos);
    pos = nl + 1;
    ++line_no;
    const std::string where = path + ":" + std::to_string(line_no);
    if (line.empty()) continue;
    const json j = parse_json_or_discarded(line);
    if (j.is_discarded() || !j.is_object() || !j.contains("type") || !j["type"].is_string())
      return Error{where + ": not a session record line (expected a JSON object with a \"type\")"};
    const std::string type = j["type"].get<std::string>();
    if (line_no == 1) {
      if (type != "start" || json_value_or(j, "format", "") != kSessionFormat)
        return Error{where + ": not a C-Human session record (expected a \"start\" line of format " + std::string(kSessionFormat) + ")"};
      f.task = json_value_or(j, "task", "");
      f.designer = json_value_or(j, "designer", "");
      f.budget_s = j.contains("budget_s") && j["budget_s"].is_number() ? j["budget_s"].get<double>() : 0;
      continue;
    }
    if (type == "submit") {
      if (!j.contains("fsm") || !j["fsm"].is_string()) return Error{where + ": the submit line has no \"fsm\" string"};
      fsm = j["fsm"].get<std::string>();
      f.elapsed_s = j.contains("t") && j["t"].is_number() ? j["t"].get<double>() : 0;
      f.over_budget = json_value_or(j, "over_budget", false);
      submitted = true;
    }
  }
  if (line_no == 0) return Error{path + ": empty session record"};
  if (!submitted) return Error{path + ": the session has no \"submit\" line: the design was never submitted (finish the session in the studio)"};
  if (f.over_budget) f.warnings.push_back(path + ": the design was submitted after the session's budget");
  return with_text(std::move(f), fsm, path + ": submitted FSM");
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
        return Error{"weight " + std::to_string(count + 1) + " '" + token + "': expected a number in [-5, 5]"};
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
    const std::string format = json_value_or(j, "format", "");
    DesignFile f;
    if (format == kFsmFormat) {
      f.kind = "fsm";
      if (!j.contains("fsm") || !j["fsm"].is_string()) return Error{path + ": fsm: expected the FSM string"};
      return with_text(std::move(f), j["fsm"].get<std::string>(), path + ": fsm");
    }
    if (format == kDesignFormat) {
      f.kind = "design";
      f.task = json_value_or(j, "task", "");
      const json best = json_value_or(j, "best", json::object());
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
    return Error{path + ": format: expected \"" + std::string(kFsmFormat) + "\" or \"" + kDesignFormat + "\", got \"" + format + "\""};
  }
  DesignFile f;
  f.kind = "text";
  return with_text(std::move(f), content, path);
}

Expected<DesignFile> load_design_file(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return Error{path + ": missing design file"};
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{path + ": cannot read the design file"};
  const std::string content((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return parse_design_file(content, path);
}

}  // namespace automode
