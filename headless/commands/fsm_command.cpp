#include <iostream>
#include <memory>

#include "core/fsm/fsm_dot.h"
#include "headless/atomic_file.h"
#include "headless/cli_error.h"
#include "headless/command.h"
#include "headless/design_input.h"
#include "headless/drawing/graphviz_render.h"

namespace automode::cli {

namespace {
LoadedDesign load_fsm_only(const DesignInput& in) {
  if (!in.weights.empty() || !in.weights_file.empty()) throw UsageError("fsm commands take an FSM, not weights");
  return load_design(in);
}
}  // namespace

void register_fsm(CLI::App& app, Action& action) {
  auto* fsm = app.add_subcommand("fsm", "check, print and draw FSM strings (the FSM may also follow as the remaining tokens)");
  fsm->require_subcommand(1);

  auto check_in = std::make_shared<DesignInput>();
  auto* check = fsm->add_subcommand("check", "validate an FSM and print its canonical AutoMoDe string");
  add_design_options(check, *check_in);
  check->callback([&action, check_in] {
    action = [check_in] {
      LoadedDesign d = load_fsm_only(*check_in);
      for (const auto& w : d.warnings) std::cerr << "warning: " << w << "\n";
      std::cout << d.text << "\n";
      return kExitOk;
    };
  });

  auto dot_in = std::make_shared<DesignInput>();
  auto* dot = fsm->add_subcommand("dot", "print the FSM as Graphviz DOT, as AutoMoDe draws it");
  add_design_options(dot, *dot_in);
  dot->callback([&action, dot_in] {
    action = [dot_in] {
      LoadedDesign d = load_fsm_only(*dot_in);
      std::cout << fsm_to_dot(d.design.fsm) << "\n";
      return kExitOk;
    };
  });

  auto svg_in = std::make_shared<DesignInput>();
  auto svg_out = std::make_shared<std::string>();
  auto* svg = fsm->add_subcommand("svg", "draw the FSM into an SVG file with Graphviz (dot layout)");
  add_design_options(svg, *svg_in);
  svg->add_option("-o,--output", *svg_out, "SVG file to write")->required();
  svg->callback([&action, svg_in, svg_out] {
    action = [svg_in, svg_out] {
      LoadedDesign d = load_fsm_only(*svg_in);
      write_file_atomically(*svg_out, render_dot_to_svg(fsm_to_dot(d.design.fsm)));
      std::cout << "wrote " << *svg_out << "\n";
      return kExitOk;
    };
  });
}

}  // namespace automode::cli
