#pragma once
/// The vector-to-wheels rule W(v) and the weak-vector rule shared by the vector behaviours
/// (modules-and-fsm.md §1).
#include "core/geometry/vec2.h"
#include "core/rm1/rm1_io.h"

namespace automode {

/// W(v): cosine rule with open hemisphere bounds, the faster wheel at vmax.
WheelCommand wheels_towards(Vec2 v, double vmax);

/// Any vector shorter than 0.1 becomes "straight ahead" (1, 0).
inline Vec2 apply_weak_vector_rule(Vec2 v) { return length(v) < 0.1 ? Vec2{1, 0} : v; }

}  // namespace automode
