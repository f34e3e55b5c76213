#include "app/live_link.h"

#include <QTimer>
#include <algorithm>

#include "app/arena_panel.h"
#include "views/arena_view.h"
#include "views/fsm_canvas.h"

namespace automode::studio {

namespace {
constexpr int kFadeIntervalMs = 30;  // ~10 steps over a flash's 0.3 s
}

LiveLink::LiveLink(QObject* parent) : QObject(parent) {
  clock_.start();
  fade_ = new QTimer(this);
  fade_->setInterval(kFadeIntervalMs);
  connect(fade_, &QTimer::timeout, this, &LiveLink::fadeFlashes);
}

void LiveLink::attach(ArenaPanel* arena, views::FsmCanvas* canvas, views::RobotInspector* inspector) {
  canvas_ = canvas;
  inspector_ = inspector;
  if (arena) {
    view_ = arena->view();
    connect(arena, &ArenaPanel::frameShown, this, &LiveLink::showFrame);
    connect(view_, &views::ArenaView::robotSelected, this, &LiveLink::selectRobot);
    const PlaybackController* playback = arena->playback();
    // the history keeps every tick's states: one copy under its lock per shown tick
    states_ = [playback](int first, int last, std::vector<int>& out) {
      out = playback->historyStates(first, last);
      return !out.empty();
    };
  }
  if (inspector_ && view_) {
    connect(inspector_, &views::RobotInspector::followChanged, view_, &views::ArenaView::setFollowSelected);
    connect(view_, &views::ArenaView::followChanged, inspector_, &views::RobotInspector::setFollow);
  }
  publish();
}

void LiveLink::setDesign(const Design& design, const QStringList& state_labels) {
  fsm_ = design.kind == Design::Kind::Fsm;
  state_count_ = fsm_ ? static_cast<int>(design.fsm.states.size()) : 0;
  if (inspector_) inspector_->setStateLabels(state_labels);
  forget();
  publish();
}

void LiveLink::forget() {
  have_shown_ = false;
  shown_ = {};
  shown_states_.clear();
  recent_.clear();
  recorded_.clear();
  flashes_.clear();
  fade_->stop();
}

std::vector<views::RobotTransition> LiveLink::transitions(int robot) const {
  if (robot < 0 || robot >= static_cast<int>(recent_.size())) return {};
  const auto& r = recent_[static_cast<size_t>(robot)];
  return {r.begin(), r.end()};
}

void LiveLink::record(int tick, int robot, int from, int to, bool flash) {
  auto& r = recent_[static_cast<size_t>(robot)];
  r.push_front({tick, from, to});
  if (static_cast<int>(r.size()) > kKeptTransitions) r.pop_back();
  if (!flash) return;
  const qint64 now = clock_.elapsed();
  auto it = std::find_if(flashes_.begin(), flashes_.end(), [&](const ActiveFlash& f) { return f.from == from && f.to == to; });
  if (it != flashes_.end()) it->lit_ms = now;
  else flashes_.push_back({from, to, now});
}

bool LiveLink::scan(int from, int to, bool flash) {
  if (!states_) return false;
  const int first = std::max({from, to - kMaxScanTicks, 0});
  if (first >= to) return true;
  const size_t n = recent_.size();
  std::vector<int> block;
  if (!states_(first, to, block) || block.size() != static_cast<size_t>(to - first + 1) * n) return false;
  for (int t = first + 1; t <= to; ++t) {
    const int* before = block.data() + static_cast<size_t>(t - 1 - first) * n;
    const int* after = before + n;
    for (size_t i = 0; i < n; ++i)
      if (before[i] != after[i]) record(t, static_cast<int>(i), before[i], after[i], flash);
  }
  return true;
}

void LiveLink::showFrame(const views::ArenaSnapshot& s) {
  const size_t n = s.robots.size();
  std::vector<int> states(n);
  for (size_t i = 0; i < n; ++i) states[i] = s.robots[i].state;
  if (s.tick > 0 && s.time_s > 0 && inspector_) inspector_->setTickSeconds(s.time_s / s.tick);

  const bool live = n > 0 && s.robots[0].readings.recorded;
  bool same_run = have_shown_ && n == shown_states_.size() && s.seed == shown_.seed;
  // a live tick before the last one kept: the run was reloaded (a scrubbed tick is never live)
  if (live && s.tick + 1 < static_cast<int>(recorded_.size())) same_run = false;
  if (!same_run) recorded_.clear();
  if (live) remember(s);
  if (!same_run || s.tick < shown_.tick) {
    // another run, or back in time: the robots' transitions up to this tick, from the history
    recent_.assign(n, {});
    flashes_.clear();
    scan(-1, s.tick, false);
  } else if (s.tick > shown_.tick && !scan(shown_.tick, s.tick, true)) {
    // no history to read: what changed between the two shown ticks, dated at the later one
    for (size_t i = 0; i < n; ++i)
      if (shown_states_[i] != states[i]) record(s.tick, static_cast<int>(i), shown_states_[i], states[i], true);
  }
  shown_ = s;
  shown_states_ = std::move(states);
  have_shown_ = true;
  if (!flashes_.empty() && !fade_->isActive()) fade_->start();
  publish();
  if (selected_ >= 0) showInspector();
}

bool LiveLink::recorded(int tick) const {
  return tick >= 0 && tick < static_cast<int>(recorded_.size()) && !recorded_[static_cast<size_t>(tick)].empty();
}

void LiveLink::remember(const views::ArenaSnapshot& s) {
  if (s.tick < 0) return;
  if (recorded_.size() <= static_cast<size_t>(s.tick)) recorded_.resize(static_cast<size_t>(s.tick) + 1);
  std::vector<Recorded>& r = recorded_[static_cast<size_t>(s.tick)];
  r.resize(s.robots.size());
  for (size_t i = 0; i < r.size(); ++i) r[i] = {s.robots[i].proximity, s.robots[i].readings};
}

void LiveLink::showInspector() {
  if (!inspector_) return;
  if (selected_ < 0 || !have_shown_) return inspector_->clear();
  const auto robot = static_cast<size_t>(selected_);
  if (robot < shown_.robots.size() && !shown_.robots[robot].readings.recorded && recorded(shown_.tick) &&
      robot < recorded_[static_cast<size_t>(shown_.tick)].size()) {
    // a scrubbed tick that was shown live: its readings from then
    views::ArenaSnapshot s = shown_;
    const Recorded& r = recorded_[static_cast<size_t>(shown_.tick)][robot];
    s.robots[robot].proximity = r.proximity;
    s.robots[robot].readings = r.readings;
    return inspector_->showRobot(selected_, s, transitions(selected_));
  }
  inspector_->showRobot(selected_, shown_, transitions(selected_));
}

void LiveLink::selectRobot(int robot) {
  selected_ = robot < 0 ? -1 : robot;
  if (view_ && view_->selectedRobot() != selected_) view_->setSelectedRobot(selected_);
  publish();
  showInspector();
}

void LiveLink::fadeFlashes() {
  const qint64 now = clock_.elapsed();
  std::erase_if(flashes_, [&](const ActiveFlash& f) { return now - f.lit_ms >= kFlashMs; });
  if (flashes_.empty()) fade_->stop();
  publish();
}

void LiveLink::publish() {
  views::FsmLiveState o;
  if (fsm_ && have_shown_) {
    int states = state_count_;
    for (int st : shown_states_) states = std::max(states, st + 1);
    o.counts.assign(static_cast<size_t>(std::max(states, 1)), 0);
    for (int st : shown_states_)
      if (st >= 0) ++o.counts[static_cast<size_t>(st)];
    o.robots = static_cast<int>(shown_states_.size());
    if (selected_ >= 0 && selected_ < o.robots) {
      o.selected_robot = selected_;
      o.selected_state = shown_states_[static_cast<size_t>(selected_)];
    }
    const qint64 now = clock_.elapsed();
    for (const ActiveFlash& f : flashes_)
      o.flashes.push_back({f.from, f.to, std::clamp(1.0 - double(now - f.lit_ms) / kFlashMs, 0.0, 1.0)});
  }
  if (o == overlay_) return;
  overlay_ = std::move(o);
  if (canvas_) canvas_->setLiveOverlay(overlay_);
  emit overlayChanged(overlay_);
}

}  // namespace automode::studio
