#include "headless/mpi_batch_waits.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>

namespace automode::cli {

namespace {

// a batch's slot time: busy, hand-over (an estimate from rank 0's clock, so capped at what the
// runs leave), and the rest, the wait at the synchronisation point
struct Split {
  double span, handover, sync;
};

Split split(const BatchRecord& b, int slots) {
  const double span = b.end_s - b.start_s;
  const double idle = std::max(0.0, slots * span - b.busy_s);
  const double handover = std::min(b.handover_s, idle);
  return {span, handover, idle - handover};
}

void add_to(IterationWaits& w, const BatchRecord& b, const Split& s, double gap_s, int slots) {
  w.batch_min = w.batches == 0 ? b.runs : std::min(w.batch_min, b.runs);
  w.batch_max = std::max(w.batch_max, b.runs);
  ++w.batches;
  w.runs += b.runs;
  w.wall_s += gap_s + s.span;
  w.busy_s += b.busy_s;
  w.handover_s += s.handover;
  w.sync_wait_s += s.sync;
  w.optimiser_wait_s += slots * gap_s;
  w.dispatcher_cpu_s += b.dispatcher_cpu_s;
}

std::string fixed(double v) {
  char s[32];
  std::snprintf(s, sizeof s, "%.6f", v);
  return s;
}

}  // namespace

double percent(double part, double whole) { return whole > 0 ? 100 * part / whole : 0; }

BatchWaits::BatchWaits(int ranks, int slots, int session) : ranks_(ranks), slots_(slots), session_(session) {
  totals_.session = session;
  totals_.phase = "all";
}

std::optional<IterationWaits> BatchWaits::add(const BatchRecord& b) {
  std::optional<IterationWaits> closed;
  if (open_ && (open_->iteration != b.iteration || open_->phase != b.phase)) closed = finish();
  if (!open_) {
    open_ = IterationWaits{};
    open_->session = session_;
    open_->iteration = b.iteration;
    open_->phase = b.phase;
  }
  const double gap = std::max(0.0, b.start_s - previous_end_s_);
  previous_end_s_ = b.end_s;
  const Split s = split(b, slots_);
  add_to(*open_, b, s, gap, slots_);
  add_to(totals_, b, s, gap, slots_);
  batch_rows_ += std::to_string(session_) + "," + std::to_string(++batch_count_) + "," + std::to_string(b.iteration) + "," +
                 b.phase + "," + std::to_string(b.runs) + "," + fixed(b.start_s) + "," + fixed(s.span) + "," + fixed(b.busy_s) +
                 "," + fixed(s.handover) + "," + fixed(s.sync) + "," + fixed(slots_ * gap) + "," + fixed(b.dispatcher_cpu_s) + "\n";
  return closed;
}

std::optional<IterationWaits> BatchWaits::finish() {
  if (!open_) return std::nullopt;
  closed_.push_back(*open_);
  open_.reset();
  return closed_.back();
}

const char* BatchWaits::waits_header() {
  return "session,iteration,phase,ranks,slots,batches,runs,batch_min,batch_mean,batch_max,wall_s,busy_s,handover_s,"
         "sync_wait_s,optimiser_wait_s,efficiency,dispatcher_cpu_s";
}

const char* BatchWaits::batches_header() {
  return "session,batch,iteration,phase,runs,start_s,wall_s,busy_s,handover_s,sync_wait_s,optimiser_wait_s,dispatcher_cpu_s";
}

std::string BatchWaits::waits_rows() const {
  std::string out;
  for (const auto& w : closed_) {
    char mean[32];
    std::snprintf(mean, sizeof mean, "%.2f", w.batches ? static_cast<double>(w.runs) / static_cast<double>(w.batches) : 0.0);
    out += std::to_string(w.session) + "," + std::to_string(w.iteration) + "," + w.phase + "," + std::to_string(ranks_) +
           "," + std::to_string(slots_) + "," + std::to_string(w.batches) + "," + std::to_string(w.runs) + "," +
           std::to_string(w.batch_min) + "," + mean + "," + std::to_string(w.batch_max) + "," + fixed(w.wall_s) + "," +
           fixed(w.busy_s) + "," + fixed(w.handover_s) + "," + fixed(w.sync_wait_s) + "," + fixed(w.optimiser_wait_s) +
           "," + fixed(w.efficiency(slots_)) + "," + fixed(w.dispatcher_cpu_s) + "\n";
  }
  return out;
}

std::string BatchWaits::summary(const IterationWaits& w, std::string_view label) const {
  const double slot_time = slots_ * w.wall_s;
  char line[320];
  std::snprintf(line, sizeof line,
                "mpi: %.*s %d %s: %ld batches of %ld-%ld runs, %.1f s; slots busy %.1f %%, waiting at the race's "
                "synchronisation points %.1f %%, for hand-over %.1f %%, for the optimiser %.1f %%; rank 0 dispatcher "
                "CPU %.2f %% of the wall time",
                static_cast<int>(label.size()), label.data(), w.iteration, w.phase.c_str(), w.batches, w.batch_min,
                w.batch_max, w.wall_s, percent(w.busy_s, slot_time), percent(w.sync_wait_s, slot_time),
                percent(w.handover_s, slot_time), percent(w.optimiser_wait_s, slot_time),
                percent(w.dispatcher_cpu_s, w.wall_s));
  return line;
}

std::optional<int> next_session(std::string_view csv, std::string_view header) {
  if (csv.empty()) return 1;
  const size_t nl = csv.find('\n');
  if (csv.substr(0, nl) != header) return std::nullopt;
  int last = 0;
  for (size_t pos = nl; pos != std::string_view::npos && pos + 1 < csv.size(); pos = csv.find('\n', pos + 1))
    last = std::max(last, std::atoi(std::string(csv.substr(pos + 1, csv.find(',', pos + 1) - pos - 1)).c_str()));
  return last + 1;
}

}  // namespace automode::cli
