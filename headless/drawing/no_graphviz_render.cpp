// Built when Graphviz's libraries are missing (a bare cluster node): `fsm svg` says so.
#include "headless/cli_error.h"
#include "headless/drawing/graphviz_render.h"

namespace automode::cli {

std::string render_dot_to_svg(const std::string&) {
  throw UsageError("fsm svg: this automode was built without Graphviz (libgraphviz-dev); `automode fsm dot` writes the "
                   "DOT text, which `dot -Tsvg` renders");
}

}  // namespace automode::cli
