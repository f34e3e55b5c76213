#pragma once
/// Which RM1.2 outputs a module reads, so that the simulator can leave unread sensors uncomputed
/// (docs/decisions.md, "Sensors nobody reads"). Ground and the RAB vector depend on past ticks
/// (RM1.2's 5-step ground window and 11-step RAB buffer); proximity, light and the neighbour count
/// only on the current one.
#include "core/modules/behaviours.h"
#include "core/modules/conditions.h"

namespace automode {

enum SensorNeed : unsigned {
  kNeedProximity = 1u << 0,
  kNeedLight = 1u << 1,
  kNeedGround = 1u << 2,      ///< rm.ground(): the window of the last 5 ticks
  kNeedNeighbours = 1u << 3,  ///< rm.neighbours(): this tick's packets
  kNeedRabVector = 1u << 4,   ///< rm.rab(): the packets of the last 11 ticks
  kNeedAll = (1u << 5) - 1,
};
/// the needs that must be met on every tick of a phase if they are met on any
inline constexpr unsigned kNeedsWithHistory = kNeedGround | kNeedRabVector;

/// what one step of behaviour `b` reads (Exploration reads proximity only when not turning)
constexpr unsigned behaviour_needs(int b) {
  switch (b) {
    case kExploration: return kNeedProximity;
    case kStop: return 0;
    case kPhototaxis:
    case kAntiPhototaxis: return kNeedLight | kNeedProximity;
    case kAttraction:
    case kRepulsion: return kNeedRabVector | kNeedProximity;
    default: return kNeedAll;  // unknown: assume everything
  }
}

/// what testing condition `c` reads
constexpr unsigned condition_needs(int c) {
  switch (c) {
    case kBlackFloor:
    case kGrayFloor:
    case kWhiteFloor: return kNeedGround;
    case kNeighborsCount:
    case kInvertedNeighborsCount: return kNeedNeighbours;
    case kFixedProbability: return 0;
    default: return kNeedAll;
  }
}

}  // namespace automode
