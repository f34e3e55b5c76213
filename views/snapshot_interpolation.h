#pragma once
/// Display frames between two ticks: at slow speeds a tick lasts longer than a frame (at 1× a tick
/// of 0.1 s spans six 60-Hz frames), so the view moves the robots smoothly from one tick's poses to
/// the next instead of showing ten still pictures a second. The shown picture lags one tick.
#include "views/arena_snapshot.h"

namespace automode::views {

/// `from` with every robot's pose moved the fraction alpha ∈ [0, 1] of the way to `to` (θ along the
/// shorter arc); tick, states, objective and overlays stay those of `from`. `to` itself when the
/// two snapshots do not hold the same robots.
ArenaSnapshot interpolate_snapshots(const ArenaSnapshot& from, const ArenaSnapshot& to, double alpha);

}  // namespace automode::views
