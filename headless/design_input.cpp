#include "headless/design_input.h"

#include <sstream>

#include "core/design/run_request.h"
#include "core/fsm/fsm_reader.h"
#include "core/fsm/fsm_writer.h"
#include "experiments/records/design_file.h"
#include "core/util/number_format.h"
#include "headless/atomic_file.h"
#include "headless/cli_error.h"
#include "tasks/task_catalog.h"
#include "tasks/task_file.h"

namespace automode::cli {

std::vector<std::string> normalise_arguments(int argc, char** argv) {
  std::vector<std::string> out;
  for (int i = 0; i < argc; ++i) {
    const std::string a = argv[i];
    if ((a == "--fsm" || a == "--weights") && i + 1 < argc) {
      out.push_back(a + "=" + argv[++i]);
    } else if (a == "--fsm-config" || a == "--nstates") {
      // the rest of the command line is the FSM, as automode_main reads it
      std::string fsm;
      for (int j = (a == "--nstates" ? i : i + 1); j < argc; ++j) fsm += (fsm.empty() ? "" : " ") + std::string(argv[j]);
      out.push_back("--fsm=" + fsm);
      break;
    } else {
      out.push_back(a);
    }
  }
  return out;
}

void add_design_options(CLI::App* c, DesignInput& in) {
  c->add_option("--design", in.design_file,
                "a design.json written by `automode design` (its best design), a C-Human session record (.jsonl, its "
                "submitted FSM) or a studio .fsm file");
  c->add_option("--fsm", in.fsm, "the FSM string (one argument), canonical or paper dialect");
  c->add_option("--fsm-file", in.fsm_file, "a file holding the FSM string");
  c->add_option("--weights", in.weights, "EvoStick network: 50 weights (one argument)");
  c->add_option("--weights-file", in.weights_file, "a file holding the 50 EvoStick weights");
  c->add_option("--controller", in.controller,
                "a U-Human controller library (.so) built against automode/controller.h (`automode controller new`)");
  c->add_option("--controller-timeout", in.controller_timeout_s,
                "seconds one tick of the controller may take before the run is stopped as hung")
      ->check(CLI::Range(0.01, 3600.0));
  c->add_flag("--lenient", in.lenient, "unknown tokens and values outside the design space become warnings");
  c->add_flag("--legacy-absolute-targets", in.legacy_targets, "read numeric targets as absolute state indices (pre-2017)");
}

namespace {
Design weights_from_text(std::string text, const std::string& source) {
  for (char& ch : text)
    if (ch == ',' || ch == '[' || ch == ']') ch = ' ';
  auto d = parse_design(std::string(kWeightsPrefix) + text);
  if (!d) throw UsageError(source + ": " + d.error().message);
  return *d;
}
}  // namespace

LoadedDesign load_design(const DesignInput& in, const std::string& fallback_fsm) {
  const int given = !in.fsm.empty() + !in.fsm_file.empty() + !in.weights.empty() + !in.weights_file.empty() +
                    !in.design_file.empty() + !in.controller.empty();
  if (given > 1)
    throw UsageError("give one design: --design, --fsm, --fsm-file, --weights, --weights-file or --controller");
  LoadedDesign out;
  if (!in.controller.empty()) {
    ExternalController c;
    c.library = in.controller;
    c.step_timeout_s = in.controller_timeout_s;
    // a library without the entry point or with another ABI is bad input, found before any run
    auto name = check_controller_library(c);
    if (!name) throw UsageError(name.error().message);
    out.design = Design::from_external(c);
    out.text = std::string(kControllerPrefix) + in.controller;
    return out;
  }
  if (!in.design_file.empty()) {
    // a design.json, a C-Human session record (its submitted FSM), a studio .fsm file or a text
    // file: read by the one design-file reader, as studies read them
    auto file = load_design_file(in.design_file);
    if (!file) throw UsageError(file.error().message);
    DesignInput text_only;
    if (file->text.rfind(kWeightsPrefix, 0) == 0) text_only.weights = file->text.substr(kWeightsPrefix.size());
    else text_only.fsm = file->text;
    LoadedDesign d = load_design(text_only);
    d.warnings.insert(d.warnings.end(), file->warnings.begin(), file->warnings.end());
    return d;
  }
  if (!in.weights.empty() || !in.weights_file.empty()) {
    const std::string text = in.weights.empty() ? read_file(in.weights_file) : in.weights;
    out.design = weights_from_text(text, in.weights.empty() ? in.weights_file : "--weights");
    std::ostringstream s;
    for (int i = 0; i < kEvoWeights; ++i) s << (i ? " " : "") << format_shortest(out.design.weights[i]);
    out.text = s.str();
    return out;
  }
  std::string text = in.fsm;
  std::string source = "--fsm";
  if (!in.fsm_file.empty()) {
    text = read_file(in.fsm_file);
    source = in.fsm_file;
  }
  if (given == 0) {
    if (fallback_fsm.empty()) throw UsageError("no design given: expected --fsm STRING or --fsm-file FILE");
    text = fallback_fsm;
    source = "default FSM";
  }
  FsmReadOptions options;
  options.lenient = in.lenient;
  options.legacy_absolute_targets = in.legacy_targets;
  auto read = read_fsm(text, options);
  if (!read) throw UsageError(source + ": " + read.error().message);
  out.design = Design::from_fsm(read->fsm);
  out.text = write_fsm(read->fsm);
  out.warnings = read->warnings;
  return out;
}

std::optional<TaskDefinition> task_of_design_file(const std::string& design_file) {
  if (design_file.empty()) return std::nullopt;
  auto file = load_design_file(design_file);
  if (!file) throw UsageError(file.error().message);
  // session records, .fsm and text files carry no task file: the task is given with --task
  if (file->kind != "design") return std::nullopt;
  if (file->task_text.empty()) throw UsageError(design_file + ": expected a design.json with its task_file");
  auto task = parse_task_json(file->task_text, design_file + ": task_file");
  if (!task) throw UsageError(task.error().message);
  return std::move(*task);
}

TaskDefinition load_task(const std::string& name) {
  auto task = find_task(name);
  if (!task) throw UsageError(task.error().message);
  return std::move(*task);
}

}  // namespace automode::cli
