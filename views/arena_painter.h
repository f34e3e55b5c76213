#pragma once
/// Paints a World and an ArenaSnapshot with QPainter, seen from above without mirroring (+x right,
/// +y up), through an ArenaTransform. Split into a static layer (floor, regions, walls, lights),
/// which ArenaView caches in a pixmap, and a moving layer (robots and their overlays), so a frame
/// costs only the robots. Also used offscreen (render_png) by the CLI.
#include <QPainter>
#include <QPolygonF>
#include <QStringList>
#include <span>

#include "simulation/world.h"
#include "views/arena_snapshot.h"
#include "views/arena_transform.h"

namespace automode::views {

struct ArenaOverlays {
  bool proximity_rays = false;  ///< the 8 proximity rays, length ∝ reading
  bool rab_links = false;       ///< a line from each robot to every sender it heard this tick
  bool trails = false;          ///< the polylines the caller passes as `trails`
  bool region = true;           ///< the objective's regions of interest
  bool operator==(const ArenaOverlays&) const = default;
};

/// Half side (m) of the square holding the arena, its walls, obstacles and lights, with a margin:
/// the world extent to give ArenaTransform.
double world_half_extent(const World& world);

/// Static layer over transform.viewport(): background, floor base and patches, the objective's
/// regions (if show_regions), walls, obstacles, lights as a yellow sun mark.
void paint_world(QPainter& painter, const ArenaTransform& transform, const World& world, bool show_regions);

/// Moving layer: trails (trails[i] = robot i's past positions in metres, if overlays.trails), RAB
/// links, proximity rays, then the robots as e-puck discs filled with state_colour(state) and a
/// heading line. Robots smaller than a few pixels are drawn at a minimum size so they stay visible.
void paint_robots(QPainter& painter, const ArenaTransform& transform, const ArenaSnapshot& snapshot,
                  const ArenaOverlays& overlays, std::span<const QPolygonF> trails = {});

/// The colour that marks the selected robot, in the arena and on its state in the PFSM graph.
QColor selected_robot_colour();

/// A ring round robot `robot` of `snapshot` (nothing if out of range), in pixels so it stays
/// visible at any zoom.
void paint_selection_ring(QPainter& painter, const ArenaTransform& transform, const ArenaSnapshot& snapshot, int robot);

/// The robot drawn under `pixel` (the nearest whose disc, as drawn, is within a few pixels), or -1.
int robot_at(const ArenaTransform& transform, const ArenaSnapshot& snapshot, QPointF pixel);

/// Both layers (either pointer may be null), for offscreen rendering.
void paint_arena(QPainter& painter, const ArenaTransform& transform, const World* world, const ArenaSnapshot* snapshot,
                 const ArenaOverlays& overlays, std::span<const QPolygonF> trails = {});

/// Time, tick, F and seed of a snapshot as one line of text in the top-right corner of `area`.
void paint_snapshot_caption(QPainter& painter, const QRectF& area, const ArenaSnapshot& snapshot);

/// Legend of the PFSM states: one row per label with the state's colour swatch, from top_left.
/// Returns the rectangle painted (empty for no labels).
QRectF paint_state_legend(QPainter& painter, QPointF top_left, const QStringList& labels);
/// Where paint_state_legend puts the swatch of `row` (for hit tests and tests).
QRectF state_legend_swatch(QPointF top_left, int row);

}  // namespace automode::views
