#include "core/rm1/reference_model_1_2.h"

#include <algorithm>

namespace automode {

void ReferenceModel12::reset(uint8_t own_id) {
  own_id_ = own_id;
  counter_ = 0;
  neighbours_ = 0;
  step_sums_.fill({});
  current_.clear();
  current_.reserve(32);
  ground_window_.fill({});
  black_total_ = white_total_ = 0;
  ground_head_ = 0;
  ground_ = 0.5;
  proximity_.fill(0);
  light_.fill(0);
}

void ReferenceModel12::update(const RawReadings& r) {
  // rab: per-sender map of this tick; a sender's first packet counts only if its bearing is not 0
  current_.clear();
  // the simulator delivers at most one packet per sender, in sender order: then the per-sender map
  // is the packets themselves, less the own id and zero bearings
  auto out_of_order = [](const RabPacket& a, const RabPacket& b) { return a.sender >= b.sender; };
  if (std::adjacent_find(r.packets.begin(), r.packets.end(), out_of_order) == r.packets.end()) {
    for (const RabPacket& p : r.packets)
      if (p.sender != own_id_ && p.bearing != 0.0) current_.push_back(p);
  } else {
    for (const RabPacket& p : r.packets) {
      if (p.sender == own_id_) continue;
      auto it = std::find_if(current_.begin(), current_.end(), [&](const RabPacket& q) { return q.sender == p.sender; });
      if (it != current_.end()) {
        *it = p;
      } else if (p.bearing != 0.0) {
        current_.push_back(p);
      }
    }
  }
  // the reference map iterates in sender-id order
  auto by_sender = [](const RabPacket& a, const RabPacket& b) { return a.sender < b.sender; };
  if (!std::is_sorted(current_.begin(), current_.end(), by_sender)) std::sort(current_.begin(), current_.end(), by_sender);
  neighbours_ = static_cast<int>(current_.size());
  // the slot of step c − 11 is overwritten: the buffer keeps stamps c − 10 … c
  Vec2 sum;
  for (const RabPacket& p : current_) sum += unit(p.bearing) * (1.0 / (1.0 + p.range_cm));
  step_sums_[counter_ % kBufferSteps] = sum;
  ++counter_;

  // ground: 5-step window of the 3 raw readings
  // the window keeps each step's black and white counts, so the totals move by one step's counts
  int black = 0, white = 0;
  for (double g : r.ground) {
    black += g < 0.03;
    white += g > 0.85;
  }
  black_total_ += black - ground_window_[ground_head_].black;
  white_total_ += white - ground_window_[ground_head_].white;
  ground_window_[ground_head_] = {black, white};
  ground_head_ = ground_head_ == 4 ? 0 : ground_head_ + 1;
  ground_ = black_total_ > 10 ? 0.0 : white_total_ > 10 ? 1.0 : 0.5;

  proximity_ = r.proximity;
  light_ = r.light;
}

SensorDirections::SensorDirections() {
  for (int i = 0; i < 8; ++i) {
    c[i] = std::cos(kSensorAngles[i]);
    s[i] = std::sin(kSensorAngles[i]);
  }
}

const SensorDirections& sensor_directions() {
  static const SensorDirections directions;
  return directions;
}

namespace {
Vec2 weighted_sum(const std::array<double, 8>& w) {
  const SensorDirections& d = sensor_directions();
  Vec2 sum;
  for (int i = 0; i < 8; ++i) sum += Vec2{d.c[i], d.s[i]} * w[i];
  return sum;
}
}  // namespace

Vec2 ReferenceModel12::prox_vector() const {
  const Vec2 sum = weighted_sum(proximity_);
  const double len = length(sum);
  return len > 1 ? sum * (1.0 / len) : sum;
}

Vec2 ReferenceModel12::light_vector() const {
  bool seen = false;
  for (double l : light_) seen = seen || l > 0.2;
  if (!seen) return {};
  const Vec2 sum = weighted_sum(light_);
  const double len = length(sum);
  return len > 0 ? sum * (1.0 / len) : Vec2{1, 0};  // angle_of(0) = 0 in the polar form
}

Vec2 ReferenceModel12::rab_vector(double alpha) const {
  Vec2 sum;
  for (const Vec2& v : step_sums_) sum += v;
  return sum * alpha;
}

PolarVector ReferenceModel12::prox() const {
  const Vec2 sum = weighted_sum(proximity_);
  double len = length(sum);
  return {std::min(1.0, len), angle_of(sum)};
}

PolarVector ReferenceModel12::light() const {
  bool seen = false;
  for (double l : light_) seen = seen || l > 0.2;
  if (!seen) return {0, 0};
  return {1, angle_of(weighted_sum(light_))};
}


PolarVector ReferenceModel12::rab(double alpha) const {
  const Vec2 sum = rab_vector(alpha);
  return {length(sum), angle_of(sum)};
}

}  // namespace automode
