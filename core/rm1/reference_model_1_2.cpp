#include "core/rm1/reference_model_1_2.h"

#include <algorithm>

namespace automode {

void ReferenceModel12::reset(uint8_t own_id) {
  own_id_ = own_id;
  counter_ = 0;
  neighbours_ = 0;
  buffer_.clear();
  buffer_.reserve(256);
  current_.clear();
  current_.reserve(32);
  ground_count_ = 0;
  ground_head_ = 0;
  proximity_.fill(0);
  light_.fill(0);
}

void ReferenceModel12::update(const RawReadings& r) {
  // rab: per-sender map of this tick; a sender's first packet counts only if its bearing is not 0
  current_.clear();
  for (const RabPacket& p : r.packets) {
    if (p.sender == own_id_) continue;
    auto it = std::find_if(current_.begin(), current_.end(), [&](const RabPacket& q) { return q.sender == p.sender; });
    if (it != current_.end()) {
      *it = p;
    } else if (p.bearing != 0.0) {
      current_.push_back(p);
    }
  }
  // the reference map iterates in sender-id order
  std::sort(current_.begin(), current_.end(), [](const RabPacket& a, const RabPacket& b) { return a.sender < b.sender; });
  neighbours_ = static_cast<int>(current_.size());
  for (const RabPacket& p : current_) buffer_.push_back({p, counter_});
  if (counter_ >= 10) {
    const uint32_t oldest = counter_ - 10;
    auto keep = std::find_if(buffer_.begin(), buffer_.end(), [&](const Buffered& b) { return b.stamp >= oldest; });
    buffer_.erase(buffer_.begin(), keep);  // entries are in stamp order: stale ones form a prefix
  }
  ++counter_;

  // ground: 5-step window of the 3 raw readings
  ground_window_[ground_head_] = r.ground;
  ground_head_ = (ground_head_ + 1) % 5;
  ground_count_ = std::min(ground_count_ + 1, 5);

  proximity_ = r.proximity;
  light_ = r.light;
}

PolarVector ReferenceModel12::prox() const {
  Vec2 sum;
  for (int i = 0; i < 8; ++i) sum += unit(kSensorAngles[i]) * proximity_[i];
  double len = length(sum);
  return {std::min(1.0, len), angle_of(sum)};
}

PolarVector ReferenceModel12::light() const {
  bool seen = false;
  Vec2 sum;
  for (int i = 0; i < 8; ++i) {
    if (light_[i] > 0.2) seen = true;
    sum += unit(kSensorAngles[i]) * light_[i];
  }
  if (!seen) return {0, 0};
  return {1, angle_of(sum)};
}

double ReferenceModel12::ground() const {
  int black = 0, white = 0;
  for (int s = 0; s < ground_count_; ++s)
    for (double g : ground_window_[s]) {
      if (g < 0.03) ++black;
      if (g > 0.85) ++white;
    }
  if (black > 10) return 0.0;
  if (white > 10) return 1.0;
  return 0.5;
}

PolarVector ReferenceModel12::rab(double alpha) const {
  Vec2 sum;
  for (const Buffered& b : buffer_) sum += unit(b.packet.bearing) * (alpha / (1.0 + b.packet.range_cm));
  return {length(sum), angle_of(sum)};
}

}  // namespace automode
