#pragma once
/// Regions, patches and the arena outline as QPainterPaths in world metres (paint them through
/// ArenaTransform::toQTransform), shared by the floor and the objective-region overlay.
#include <QPainterPath>

#include "core/geometry/dodecagon.h"
#include "core/geometry/shapes.h"

namespace automode::views {

/// the arena's free interior (a closed dodecagon)
QPainterPath arena_path(const Dodecagon& arena);
/// a region's outline; a half-plane (unbounded) is cut to `bounds`. Curves stay curves: paint
/// with the arena as the painter's clip path rather than intersecting paths, which flattens
/// metre-sized circles into octagons.
QPainterPath region_path(const Region& region, const QRectF& bounds = QRectF(-100, -100, 200, 200));

}  // namespace automode::views
