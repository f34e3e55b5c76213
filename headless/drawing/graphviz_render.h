#pragma once
/// Lays out DOT text with Graphviz (dot) and renders it to SVG in memory.
#include <string>

namespace automode::cli {

/// SVG text of the graph; throws UsageError when Graphviz refuses the graph.
std::string render_dot_to_svg(const std::string& dot);

}  // namespace automode::cli
