// automode export: a design for deployment — AutoMoDe's FSM string, an ARGoS experiment file, or an
// ARGoS3-NEAT genome (docs/deployment.md).
#include <iostream>
#include <memory>
#include <optional>

#include <nlohmann/json.hpp>

#include "core/fsm/automode_export.h"
#include "core/fsm/fsm_writer.h"
#include "core/neural/neat_genome_export.h"
#include "core/util/json_document.h"
#include "core/util/number_format.h"
#include "experiments/records/fsm_file.h"
#include "headless/argos_paths.h"
#include "headless/atomic_file.h"
#include "headless/cli_error.h"
#include "headless/command.h"
#include "headless/design_input.h"
#include "simulation/placement.h"
#include "simulation/world.h"
#include "tasks/argos_export.h"

namespace automode::cli {

namespace {


struct ExportRequest {
  DesignInput design;
  std::string to;
  std::string task;
  std::string output;
  uint64_t seed = 1;
  bool visualization = false;
  std::optional<std::string> automode_library;  // nullopt: from the environment, the config file or the default
  std::optional<std::string> loop_functions_build;
};

bool looks_like_number(const std::string& text) {
  const size_t start = text.find_first_not_of(" \t\r\n[");
  if (start == std::string::npos) return false;
  const size_t end = text.find_first_of(" \t\r\n,]", start);
  return parse_real(std::string_view(text).substr(start, end == std::string::npos ? end : end - start)).has_value();
}

// --design FILE may be a design.json, an .fsm file, a text file with an FSM string or 50 weights;
// turn the last three into the options load_design reads. Returns the name errors should use.
std::string resolve_design_file(DesignInput& in) {
  const std::string path = in.design_file;
  if (path.ends_with(".jsonl")) return path;  // a C-Human session record: load_design reads its submitted FSM
  const std::string text = read_file(path);
  const nlohmann::json j = parse_json_or_discarded(text);
  if (!j.is_discarded() && j.is_object()) {
    if (j.contains("best")) return path;  // design.json: load_design's own format
    in.design_file.clear();
    if (!j.contains("fsm")) throw UsageError(path + ": expected a design.json (with \"best\") or an .fsm file (with \"fsm\")");
    auto file = parse_fsm_file_text(text, path);  // the studio's .fsm reader
    if (!file) throw UsageError(file.error().message);
    in.fsm = write_fsm(file->fsm);
    return path + ": \"fsm\"";
  }
  if (!j.is_discarded() && !j.is_array())
    throw UsageError(path + ": expected a design.json, an .fsm file, an FSM string or 50 weights");
  in.design_file.clear();
  const size_t start = text.find_first_not_of(" \t\r\n");
  if (start != std::string::npos && text.compare(start, 8, "weights:") == 0) {
    in.weights = text.substr(start + 8);
  } else if (j.is_array() || looks_like_number(text)) {
    in.weights_file = path;
  } else {
    in.fsm_file = path;
  }
  return path;
}

LoadedDesign load_export_design(ExportRequest& r, std::string& source) {
  source = !r.design.design_file.empty() ? r.design.design_file
           : !r.design.fsm_file.empty()  ? r.design.fsm_file
           : !r.design.weights_file.empty() ? r.design.weights_file
           : !r.design.weights.empty()   ? "--weights"
           : !r.design.controller.empty() ? "--controller " + r.design.controller
                                         : "--fsm";
  DesignInput in = r.design;
  if (!in.design_file.empty()) {
    // load_design's own check, before --design is turned into another option
    const int given = !in.fsm.empty() + !in.fsm_file.empty() + !in.weights.empty() + !in.weights_file.empty();
    if (given > 0) throw UsageError("give one design: --design, --fsm, --fsm-file, --weights or --weights-file");
    const std::string shown = resolve_design_file(in);
    try {
      return load_design(in);
    } catch (const UsageError& e) {
      // errors of the rewritten options name the file, not the option
      std::string what = e.what();
      for (const std::string prefix : {"--fsm: ", "--weights: "})
        if (what.starts_with(prefix)) what = shown + ": " + what.substr(prefix.size());
      throw UsageError(what);
    }
  }
  return load_design(in);
}

void emit(const ExportRequest& r, const std::string& content) {
  if (r.output.empty()) {
    std::cout << content;
    return;
  }
  write_file_atomically(r.output, content);
  std::cout << "wrote " << r.output << "\n";
}

int run_export(ExportRequest& r) {
  if (r.to != "automode" && r.to != "argos" && r.to != "neat")
    throw UsageError("--to " + r.to + ": expected automode, argos or neat");
  if (r.to != "argos" && !r.task.empty()) throw UsageError("--task applies to --to argos only");
  if (r.to == "argos" && r.task.empty())
    throw UsageError("--to argos needs --task NAME (a built-in task id or a task file)");

  std::string source;
  const LoadedDesign d = load_export_design(r, source);
  for (const auto& w : d.warnings) std::cerr << "warning: " << w << "\n";

  if (r.to == "neat") {
    if (d.design.kind == Design::Kind::Fsm)
      throw UsageError(source + ": an FSM cannot be exported as an ARGoS3-NEAT genome; use --to automode or --to argos");
    if (d.design.kind != Design::Kind::Network)
      throw UsageError(source + ": only EvoStick designs (50 weights) can be exported as a genome");
    emit(r, neat_genome_text(d.design.weights));
    return kExitOk;
  }

  if (d.design.kind == Design::Kind::Network)
    throw UsageError(source + ": an EvoStick design (50 weights) does not run on automode_controller; use --to neat");
  if (d.design.kind == Design::Kind::External)
    throw UsageError(source + ": a U-Human controller library is C++ for the studio's host, not an AutoMoDe FSM; "
                     "only FSM designs are exported to " + r.to);
  if (d.design.kind != Design::Kind::Fsm)
    throw UsageError(source + ": only FSM and EvoStick designs can be exported");
  auto fsm = automode_fsm_string(d.design.fsm);
  if (!fsm) throw UsageError(source + ": " + fsm.error().message);
  if (r.to == "automode") {
    emit(r, *fsm + "\n");
    return kExitOk;
  }

  const TaskDefinition task = load_task(r.task);
  if (r.seed < 1 || r.seed > 0xffffffffULL)
    throw UsageError("--seed " + std::to_string(r.seed) + ": ARGoS takes a random_seed of 1..4294967295");
  // the e-pucks stand where the studio's run with this seed starts
  const World world(task);
  RandomStream placement(r.seed, StreamKind::Placement, 0);
  auto poses = place_robots(world.geometry, task.robot_count, placement);
  if (!poses) throw UsageError("task " + task.id + ", seed " + std::to_string(r.seed) + ": " + poses.error().message);

  const EnvLookup env = process_environment();
  const ArgosPaths paths = resolve_argos_paths(r.automode_library, r.loop_functions_build, env);
  // say where each path came from, and how to set it once when it is the default
  auto note = [config = argos_config_path(env)](const char* what, const ArgosPath& p, const char* option,
                                                const char* env_name, const char* key) {
    std::cerr << "note: " << what << " " << p.value << " ("
              << (p.source != "default" ? "from " + p.source
                                        : "default; set " + std::string(option) + ", $" + env_name + " or \"" + key +
                                              "\" in " + config)
              << ")\n";
  };
  note("AutoMoDe library", paths.automode_library, "--automode-library", kAutomodeLibraryEnv, kAutomodeLibraryKey);
  note("loop functions build", paths.loop_functions_build, "--loop-functions-build", kLoopFunctionsBuildEnv,
       kLoopFunctionsBuildKey);

  ArgosExportOptions options;
  options.fsm = *fsm;
  options.random_seed = static_cast<uint32_t>(r.seed);
  options.initial_poses = std::move(*poses);
  options.automode_library = paths.automode_library.value;
  options.loop_functions_build = paths.loop_functions_build.value;
  options.visualization = r.visualization;
  auto exported = export_argos(task, options);
  if (!exported) throw UsageError(exported.error().message);

  if (exported->loop_function) {
    const ArgosLoopFunction& l = *exported->loop_function;
    std::cerr << "note: task " << task.id << " uses the loop function " << l.label << " (" << l.library << ", "
              << l.source << "); known differences from the task:\n";
    for (const auto& n : exported->notes) std::cerr << "  - " << n << "\n";
  } else {
    for (const auto& n : exported->notes) std::cerr << "note: " << n << "\n";
  }
  emit(r, exported->xml);
  return kExitOk;
}

}  // namespace

void register_export(CLI::App& app, Action& action) {
  auto* c = app.add_subcommand("export", "export a design for deployment: AutoMoDe's FSM string, an ARGoS .argos "
                                         "experiment, or an ARGoS3-NEAT genome (docs/deployment.md)");
  auto r = std::make_shared<ExportRequest>();
  add_design_options(c, r->design);
  // --design is registered by add_design_options; here it also takes .fsm files, FSM strings and weights
  c->get_option("--design")->description(
      "the design: a design.json, an .fsm file, or a text file with an FSM string or 50 weights");
  c->add_option("--to", r->to, "automode (FSM string), argos (.argos experiment) or neat (genome file)")->required();
  c->add_option("--task", r->task, "--to argos: task id or task file");
  c->add_option("-o,--output", r->output, "file to write (atomically); standard output otherwise");
  c->add_option("--seed", r->seed, "--to argos: ARGoS random_seed and the studio placement of the e-pucks (default 1)");
  c->add_flag("--visualization", r->visualization, "--to argos: a qt-opengl view instead of a headless run");
  const std::string config = "$XDG_CONFIG_HOME/automode-studio/argos.json (~/.config/… without XDG_CONFIG_HOME)";
  c->add_option("--automode-library", r->automode_library,
                std::string("--to argos: path of AutoMoDe's libautomode.so; else $") + kAutomodeLibraryEnv + ", else \"" +
                    kAutomodeLibraryKey + "\" in " + config + ", else " + ArgosExportOptions{}.automode_library);
  c->add_option("--loop-functions-build", r->loop_functions_build,
                std::string("--to argos: build directory of experiments-loop-functions; else $") +
                    kLoopFunctionsBuildEnv + ", else \"" + kLoopFunctionsBuildKey + "\" in that file, else " +
                    ArgosExportOptions{}.loop_functions_build);
  c->callback([&action, r] { action = [r] { return run_export(*r); }; });
}

}  // namespace automode::cli
