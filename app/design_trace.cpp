#include "app/design_trace.h"

#include <QFile>
#include <cmath>
#include <nlohmann/json.hpp>

#include "core/design/evostick.h"
#include "core/util/csv.h"
#include "core/util/json_document.h"

namespace automode::studio {

namespace {

constexpr int64_t kLedgerChunk = 8 << 20;  // bytes of evaluations.csv read per update

// reads `path` from `at` (at most `limit` bytes, < 0: all); complete lines go to `on_line`, a torn end stays in `rest`
template <typename F>
bool read_lines(const QString& path, int64_t& at, std::string& rest, int64_t limit, bool& reset, F&& on_line) {
  reset = false;
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly)) return true;
  if (f.size() < at) {  // rewritten from the start
    reset = true;
    return false;
  }
  if (!f.seek(at)) return true;
  const QByteArray chunk = limit < 0 ? f.readAll() : f.read(limit);
  at += chunk.size();
  rest.append(chunk.constData(), static_cast<size_t>(chunk.size()));
  size_t start = 0;
  for (size_t nl; (nl = rest.find('\n', start)) != std::string::npos; start = nl + 1) on_line(rest.substr(start, nl - start));
  rest.erase(0, start);
  return at >= f.size();
}

}  // namespace

void DesignTrace::setDirectory(const QString& dir) {
  *this = DesignTrace();
  dir_ = dir;
}

bool DesignTrace::update() {
  if (dir_.isEmpty()) return false;
  const size_t best = best_.size(), elites = elites_.size();
  const std::string current = currentBest();
  readLedger();
  // a log line may name candidates of ledger rows not read yet: the log waits for the ledger
  if (caught_up_) readLog();
  return best_.size() != best || elites_.size() != elites || currentBest() != current;
}

void DesignTrace::readLedger() {
  bool reset = false;
  auto row = [&](const std::string& line) {
    if (!ledger_header_) {
      ledger_header_ = true;
      return;
    }
    // run,design_id,method,iteration,phase,task,instance,candidate,seed,score,cost,flags,wall_ms,version,n_sub,"design"
    std::vector<std::string> f;
    if (!split_csv_line(line, f) || f.size() < 16) return;  // malformed: the ledger reader's business (DesignJob refuses it)
    std::string& design = f[15];
    try {
      const int iteration = std::stoi(f[3]);
      const int64_t candidate = std::stoll(f[7]);
      const double cost = f[10] == "inf" ? INFINITY : std::stod(f[10]);
      designs_.try_emplace(candidate, std::move(design));
      Cost& c = costs_[{iteration, candidate}];
      c.sum += cost;
      ++c.n;
    } catch (const std::exception&) {
      // a malformed row is the ledger reader's business (DesignJob refuses it); skip it here
    }
  };
  caught_up_ = read_lines(dir_ + "/evaluations.csv", ledger_at_, ledger_rest_, kLedgerChunk, reset, row);
  if (reset) {
    const QString dir = dir_;
    setDirectory(dir);
    caught_up_ = false;
  }
}

void DesignTrace::readLog() {
  bool reset = false;
  read_lines(dir_ + "/log.jsonl", log_at_, log_rest_, -1, reset, [&](const std::string& line) { logLine(line); });
  if (reset) {  // a resumed design rewrites its log from the start: read it again
    log_at_ = 0;
    log_rest_.clear();
    race_base_ = 0;
    best_.clear();
    elites_.clear();
    read_lines(dir_ + "/log.jsonl", log_at_, log_rest_, -1, reset, [&](const std::string& line) { logLine(line); });
  }
}

void DesignTrace::logLine(const std::string& line) {
  const auto j = parse_json_or_discarded(line);
  if (!j.is_object() || !j.contains("event") || !j["event"].is_string()) return;
  const std::string event = j["event"].get<std::string>();
  try {
    if (event == "race_step") {
      best_.push_back({race_base_ + j.at("runs_used").get<long>(), j.at("best_mean_cost").get<double>(),
                       j.at("iteration").get<int>(), j.at("best").get<int64_t>()});
    } else if (event == "race_end") {
      const int iteration = j.at("iteration").get<int>();
      const long runs = race_base_ + j.at("runs_used").get<long>();
      for (const auto& id : j.at("elites")) {
        const auto it = costs_.find({iteration, id.get<int64_t>()});
        if (it != costs_.end() && it->second.n > 0)
          elites_.push_back({runs, it->second.sum / it->second.n, iteration, id.get<int64_t>()});
      }
      race_base_ = runs;
    } else if (event == "generation" || event == "post_evaluation") {
      // candidate ids are (generation − 1) · population + index (evostick.cpp)
      const int generation = j.at("generation").get<int>();
      const int64_t id = static_cast<int64_t>(generation - 1) * EvoStickSettings{}.population + j.at("best_index").get<int>();
      const ConvergencePoint p{j.at("runs_used").get<long>(), -j.at("best_fitness").get<double>(), generation, id};
      best_.push_back(p);
      elites_.push_back(p);
    }
  } catch (const nlohmann::json::exception&) {
    // an event without the fields above (another version's log): not plotted
  }
}

std::string DesignTrace::currentBest() const {
  for (auto it = best_.rbegin(); it != best_.rend(); ++it)
    if (auto d = designs_.find(it->candidate); d != designs_.end()) return d->second;
  return {};
}

}  // namespace automode::studio
