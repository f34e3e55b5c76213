#pragma once
/// The regions of interest of a task's objective, for the arena's region overlay. There is no
/// generic accessor on ObjectiveDefinition, so this knows the six library measures (dynamic_cast);
/// a user measure has none.
#include <string>
#include <vector>

#include "core/geometry/shapes.h"
#include "tasks/objectives/objective.h"

namespace automode::views {

enum class RegionRole {
  Target,     ///< robots counted in it (count_in_region, max_region_fraction)
  Source,     ///< foraging source
  Nest,       ///< foraging nest
  Forbidden,  ///< CFA's forbidden areas
  Domain,     ///< the area a coverage measure covers (CFA domain, SPC square, LCN clip disc)
  Perimeter,  ///< SPC's circle: robots within `band` of it count as on the perimeter
};

struct ObjectiveRegion {
  Region shape;
  RegionRole role = RegionRole::Target;
  std::string label;  ///< short, e.g. "target", "forbidden"
  double band = 0;    ///< half width of a Perimeter's band (m)
};

/// The regions of `definition` (null or unknown measure: none).
std::vector<ObjectiveRegion> objective_regions(const ObjectiveDefinition* definition);

}  // namespace automode::views
