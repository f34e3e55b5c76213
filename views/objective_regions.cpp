#include "views/objective_regions.h"

#include "tasks/objectives/area_perimeter_coverage.h"
#include "tasks/objectives/count_in_region.h"
#include "tasks/objectives/foraging_deliveries.h"
#include "tasks/objectives/largest_component_coverage.h"
#include "tasks/objectives/max_region_fraction.h"
#include "tasks/objectives/mean_distance_to_allowed_robot.h"

namespace automode::views {

std::vector<ObjectiveRegion> objective_regions(const ObjectiveDefinition* d) {
  std::vector<ObjectiveRegion> out;
  if (!d) return out;
  if (auto* c = dynamic_cast<const CountInRegion*>(d)) {
    out.push_back({c->params().region, RegionRole::Target, "target"});
  } else if (auto* m = dynamic_cast<const MaxRegionFraction*>(d)) {
    for (const Region& r : m->params().regions) out.push_back({r, RegionRole::Target, "target"});
  } else if (auto* f = dynamic_cast<const ForagingDeliveries*>(d)) {
    for (const Region& r : f->params().sources) out.push_back({r, RegionRole::Source, "source"});
    out.push_back({f->params().nest, RegionRole::Nest, "nest"});
  } else if (auto* l = dynamic_cast<const LargestComponentCoverage*>(d)) {
    if (l->params().clip_disc_radius > 0)
      out.push_back({Circle{{0, 0}, l->params().clip_disc_radius}, RegionRole::Domain, "clip"});
  } else if (auto* c = dynamic_cast<const MeanDistanceToAllowedRobot*>(d)) {
    if (c->params().domain) out.push_back({*c->params().domain, RegionRole::Domain, "domain"});
    for (const Region& r : c->params().forbidden) out.push_back({r, RegionRole::Forbidden, "forbidden"});
  } else if (auto* s = dynamic_cast<const AreaPerimeterCoverage*>(d)) {
    out.push_back({s->params().square, RegionRole::Domain, "area"});
    out.push_back({s->params().circle, RegionRole::Perimeter, "perimeter", s->params().tolerance});
  }
  return out;
}

}  // namespace automode::views
