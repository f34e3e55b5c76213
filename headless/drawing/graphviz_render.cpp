#include "headless/drawing/graphviz_render.h"

#include <graphviz/gvc.h>

#include <memory>

#include "headless/cli_error.h"

namespace automode::cli {

std::string render_dot_to_svg(const std::string& dot) {
  std::unique_ptr<GVC_t, int (*)(GVC_t*)> gvc(gvContext(), gvFreeContext);
  Agraph_t* graph = agmemread(dot.c_str());
  if (!graph) throw UsageError("Graphviz could not read the DOT text");
  std::string svg;
  if (gvLayout(gvc.get(), graph, "dot") == 0) {
    char* data = nullptr;
    unsigned int length = 0;
    if (gvRenderData(gvc.get(), graph, "svg", &data, &length) == 0 && data) svg.assign(data, length);
    gvFreeRenderData(data);
    gvFreeLayout(gvc.get(), graph);
  }
  agclose(graph);
  if (svg.empty()) throw UsageError("Graphviz could not lay out the graph (is the dot layout plugin installed?)");
  return svg;
}

}  // namespace automode::cli
