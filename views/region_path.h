#pragma once
/// Regions, patches and the arena outline as QPainterPaths in world metres (paint them through
/// ArenaTransform::toQTransform), shared by the floor and the objective-region overlay.
#include <QPainterPath>

#include "core/geometry/dodecagon.h"
#include "core/geometry/shapes.h"

namespace automode::views {

/// the arena's free interior (a closed dodecagon)
QPainterPath arena_path(const Dodecagon& arena);
/// a region clipped to `clip` (half-planes are unbounded, so they need the arena to be drawn)
QPainterPath region_path(const Region& region, const QPainterPath& clip);

}  // namespace automode::views
