#include "core/design/irace_model.h"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "core/statistics/distributions.h"
#include "core/util/number_format.h"

namespace automode {

namespace {

constexpr double kRobertThreshold = 6.0;

// Robert (1995): z ~ N(0, 1) truncated to [lo, hi] with 0 < lo < hi
double robert(double lo, double hi, RandomStream& rng) {
  // narrow interval: uniform proposal, acceptance exp((lo² − z²)/2) ≥ 1/e
  if ((hi - lo) * (hi + lo) <= 2) {
    for (;;) {
      const double z = rng.uniform(lo, hi);
      if (rng.uniform() <= std::exp((lo * lo - z * z) / 2)) return z;
    }
  }
  // translated exponential proposal with the optimal rate
  const double rate = (lo + std::sqrt(lo * lo + 4)) / 2;
  for (;;) {
    const double z = lo - std::log(1 - rng.uniform()) / rate;
    if (z > hi) continue;
    if (rng.uniform() <= std::exp(-(z - rate) * (z - rate) / 2)) return z;
  }
}

// z ~ N(0, 1) truncated to [lo, hi] with lo ≤ 0, where Φ keeps its precision
double inverse_cdf(double lo, double hi, RandomStream& rng) {
  const double pa = normal_cdf(lo), pb = normal_cdf(hi);
  const double z = normal_quantile(pa + (pb - pa) * rng.uniform());
  // Φ⁻¹(0) = −inf when the lower end is far out
  return std::isnan(z) ? lo : std::clamp(z, lo, hi);
}

int draw_categorical(const std::vector<double>& probabilities, RandomStream& rng) {
  double total = 0;
  for (double p : probabilities) total += p;
  const double u = rng.uniform() * total;
  double acc = 0;
  int last = 0;
  for (size_t n = 0; n < probabilities.size(); ++n) {
    if (probabilities[n] <= 0) continue;
    acc += probabilities[n];
    last = static_cast<int>(n);
    if (u < acc) return last;
  }
  return last;
}

void normalise(std::vector<double>& p) {
  double total = 0;
  for (double v : p) total += v;
  if (total > 0)
    for (double& v : p) v /= total;
}

std::string optional_text(const std::optional<double>& v) { return v ? format_shortest(*v) : "NA"; }

std::vector<std::string_view> split(std::string_view line) {
  std::vector<std::string_view> tokens;
  size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    size_t j = i;
    while (j < line.size() && line[j] != ' ' && line[j] != '\t' && line[j] != '\r') ++j;
    if (j > i) tokens.push_back(line.substr(i, j - i));
    i = j;
  }
  return tokens;
}

}  // namespace

double truncated_normal(double mu, double sigma, double a, double b, RandomStream& rng) {
  if (!(b > a)) return a;
  if (!(sigma > 0) || !std::isfinite(sigma)) return std::clamp(mu, a, b);
  const double lo = (a - mu) / sigma, hi = (b - mu) / sigma;
  double z;
  if (lo >= kRobertThreshold)
    z = robert(lo, hi, rng);
  else if (hi <= -kRobertThreshold)
    z = -robert(-hi, -lo, rng);
  else if (lo > 0)
    z = -inverse_cdf(-hi, -lo, rng);  // mirrored into the lower half
  else
    z = inverse_cdf(lo, hi, rng);
  return std::clamp(mu + sigma * z, a, b);
}

IraceModel::IraceModel(ParameterSpace space, IraceModelOptions options)
    : space_(std::move(space)), options_(options) {}

int IraceModel::find(int64_t id) const {
  for (size_t e = 0; e < elites_.size(); ++e)
    if (elites_[e].id == id) return static_cast<int>(e);
  return -1;
}

int IraceModel::dimension(std::optional<int> d) const {
  const int value = d ? *d : space_.d();
  return std::max(1, value);
}

ModelEntry IraceModel::initial_entry(int index) const {
  const SpaceParameter& p = space_.parameter(index);
  ModelEntry entry;
  if (p.type == SpaceParameterType::Categorical) {
    entry.probabilities.assign(p.levels.size(), 1.0 / static_cast<double>(p.levels.size()));
  } else {
    // a dependent domain's sd is in units normalised to its current domain
    entry.sd = p.upper_from ? 0.5 : (p.ub - p.lb) / 2;
  }
  return entry;
}

const ModelEntry& IraceModel::entry(int64_t id, int index) const {
  const int e = find(id);
  assert(e >= 0);
  return entries_[static_cast<size_t>(e)][static_cast<size_t>(index)];
}

void IraceModel::set_elites(std::vector<ModelElite> ranked) {
  std::vector<std::vector<ModelEntry>> entries;
  entries.reserve(ranked.size());
  for (const ModelElite& elite : ranked) {
    assert(static_cast<int>(elite.values.size()) == space_.size());
    std::vector<ModelEntry> own;
    if (const int e = find(elite.id); e >= 0) {
      own = entries_[static_cast<size_t>(e)];
    } else if (const int pe = elite.parent ? find(*elite.parent) : -1; pe >= 0) {
      own = entries_[static_cast<size_t>(pe)];
    } else {
      for (int k = 0; k < space_.size(); ++k) own.push_back(initial_entry(k));
    }
    // the lineage remembers the last active value of every numerical parameter
    for (int k = 0; k < space_.size(); ++k)
      if (space_.parameter(k).numerical() && elite.values[static_cast<size_t>(k)])
        own[static_cast<size_t>(k)].last_value = elite.values[static_cast<size_t>(k)];
    entries.push_back(std::move(own));
  }
  elites_ = std::move(ranked);
  entries_ = std::move(entries);
}

void IraceModel::update(int iteration, int n_iter, int n_new, std::optional<int> d) {
  assert(iteration >= 2 && n_iter >= 1 && n_new >= 1);
  const int dd = dimension(d);
  const double shrink = std::pow(1.0 / n_new, 1.0 / dd);
  const double weight = static_cast<double>(iteration - 1) / n_iter;
  const double cap = std::pow(0.2, 1.0 / dd);
  for (size_t e = 0; e < elites_.size(); ++e) {
    for (int k = 0; k < space_.size(); ++k) {
      ModelEntry& entry = entries_[e][static_cast<size_t>(k)];
      const auto& value = elites_[e].values[static_cast<size_t>(k)];
      if (space_.parameter(k).numerical()) {
        // irace 3.5 shrinks even when the elite has no value
        entry.sd *= shrink;
        continue;
      }
      if (!value) continue;
      for (double& p : entry.probabilities) p *= 1 - weight;
      entry.probabilities.at(static_cast<size_t>(*value)) += weight;
      normalise(entry.probabilities);
      if (options_.elitist) {
        for (double& p : entry.probabilities) p = std::min(p, cap);
        normalise(entry.probabilities);
      }
    }
  }
}

int64_t IraceModel::choose_parent(RandomStream& rng) const {
  assert(!elites_.empty());
  const int64_t count = static_cast<int64_t>(elites_.size());
  const double u = rng.uniform() * static_cast<double>(count * (count + 1) / 2);
  double acc = 0;
  for (int64_t r = 1; r <= count; ++r) {
    acc += static_cast<double>(count - r + 1);
    if (u < acc) return elites_[static_cast<size_t>(r - 1)].id;
  }
  return elites_.back().id;
}

double IraceModel::draw_numerical(int index, const ModelEntry& entry, std::optional<double> parent_value,
                                  const Configuration& child, RandomStream& rng) const {
  const SpaceParameter& p = space_.parameter(index);
  const auto [lb, ub] = space_.bounds(index, child);
  // an inactive parent value falls back on the lineage's last one, else on a uniform draw
  const std::optional<double> mean = parent_value ? parent_value : entry.last_value;
  if (!mean) return space_.sample_uniform_value(index, child, rng);
  if (p.upper_from) {
    if (lb == ub) return lb;
    const double m = ub + 1 - lb;
    const double centre = (std::min(*mean, ub) - lb + 0.5) / m;
    const double u = truncated_normal(centre, entry.sd, 0, 1, rng);
    return std::clamp(lb + std::floor(u * m), lb, ub);
  }
  if (p.type == SpaceParameterType::Integer) {
    const double x = truncated_normal(*mean + 0.5, entry.sd, lb, ub + 1, rng);
    return std::clamp(std::floor(x), lb, ub);
  }
  const double x = truncated_normal(*mean, entry.sd, lb, ub, rng);
  return std::clamp(space_.round_real(x), lb, ub);
}

ModelSample IraceModel::sample_from(int64_t parent, RandomStream& rng) const {
  const int e = find(parent);
  assert(e >= 0);
  const ModelElite& elite = elites_[static_cast<size_t>(e)];
  const auto& entries = entries_[static_cast<size_t>(e)];
  ModelSample out{Configuration(static_cast<size_t>(space_.size())), parent};
  for (int k : space_.sampling_order()) {
    if (!space_.is_active(k, out.values)) continue;
    const ModelEntry& entry = entries[static_cast<size_t>(k)];
    out.values[static_cast<size_t>(k)] =
        space_.parameter(k).numerical()
            ? draw_numerical(k, entry, elite.values[static_cast<size_t>(k)], out.values, rng)
            : static_cast<double>(draw_categorical(entry.probabilities, rng));
  }
  return out;
}

ModelSample IraceModel::sample(RandomStream& rng) const { return sample_from(choose_parent(rng), rng); }

std::vector<ModelSample> IraceModel::sample(int count, RandomStream& rng) const {
  std::vector<ModelSample> out;
  out.reserve(static_cast<size_t>(std::max(0, count)));
  for (int n = 0; n < count; ++n) out.push_back(sample(rng));
  return out;
}

std::vector<int64_t> IraceModel::restart_ids(std::span<const ModelSample> fresh) const {
  struct Candidate {
    const Configuration* values;
    int64_t model_id;
  };
  std::vector<Candidate> all;
  for (const auto& elite : elites_) all.push_back({&elite.values, elite.id});
  for (const auto& s : fresh) all.push_back({&s.values, s.parent});
  std::vector<bool> involved(all.size(), false);
  for (size_t a = 0; a < all.size(); ++a)
    for (size_t b = a + 1; b < all.size(); ++b) {
      if (involved[a] && involved[b]) continue;
      if (space_.similar(*all[a].values, *all[b].values, options_.similarity_threshold))
        involved[a] = involved[b] = true;
    }
  std::vector<int64_t> ids;
  for (size_t n = 0; n < all.size(); ++n)
    if (involved[n] && std::find(ids.begin(), ids.end(), all[n].model_id) == ids.end())
      ids.push_back(all[n].model_id);
  return ids;
}

void IraceModel::soft_restart(std::span<const int64_t> ids, int n_new, std::optional<int> d) {
  assert(n_new >= 1);
  const int dd = dimension(d);
  const double grow = std::pow(static_cast<double>(n_new), 2.0 / dd);
  const double shrink = std::pow(1.0 / n_new, 1.0 / dd);
  for (int64_t id : ids) {
    const int e = find(id);
    if (e < 0) continue;
    for (int k = 0; k < space_.size(); ++k) {
      ModelEntry& entry = entries_[static_cast<size_t>(e)][static_cast<size_t>(k)];
      if (space_.parameter(k).numerical()) {
        entry.sd = std::min(entry.sd * grow, initial_entry(k).sd * shrink);
        continue;
      }
      const double top = *std::max_element(entry.probabilities.begin(), entry.probabilities.end());
      for (double& p : entry.probabilities) p = 0.9 * p + 0.1 * top;
      normalise(entry.probabilities);
    }
  }
}

std::string IraceModel::serialize() const {
  std::string out = "irace-model 1\n";
  out += "options " + std::string(options_.elitist ? "1" : "0") + " " + format_shortest(options_.similarity_threshold) + "\n";
  out += "parameters " + std::to_string(space_.size()) + "\n";
  out += "elites " + std::to_string(elites_.size()) + "\n";
  for (size_t e = 0; e < elites_.size(); ++e) {
    const ModelElite& elite = elites_[e];
    out += "elite " + std::to_string(elite.id) + " " + (elite.parent ? std::to_string(*elite.parent) : "NA") + "\n";
    out += "values";
    for (const auto& v : elite.values) out += " " + optional_text(v);
    out += "\n";
    for (int k = 0; k < space_.size(); ++k) {
      const ModelEntry& entry = entries_[e][static_cast<size_t>(k)];
      if (space_.parameter(k).numerical()) {
        out += "n " + format_shortest(entry.sd) + " " + optional_text(entry.last_value) + "\n";
      } else {
        out += "c";
        for (double p : entry.probabilities) out += " " + format_shortest(p);
        out += "\n";
      }
    }
  }
  return out;
}

Expected<IraceModel> IraceModel::deserialize(ParameterSpace space, std::string_view text) {
  std::vector<std::string_view> lines;
  size_t start = 0;
  while (start <= text.size()) {
    size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(start, end - start);
    if (!split(line).empty()) lines.push_back(line);
    start = end + 1;
  }
  size_t at = 0;
  auto fail = [&](const std::string& what) {
    return Error{"irace model, record " + std::to_string(at + 1) + ": " + what};
  };
  auto next = [&](std::string_view head, size_t min_tokens) -> std::optional<std::vector<std::string_view>> {
    if (at >= lines.size()) return std::nullopt;
    auto tokens = split(lines[at]);
    if (tokens.front() != head || tokens.size() < min_tokens) return std::nullopt;
    return tokens;
  };
  auto optional_value = [](std::string_view token) -> std::optional<std::optional<double>> {
    if (token == "NA") return std::optional<double>{};
    auto v = parse_real(token);
    if (!v) return std::nullopt;
    return std::optional<double>{*v};
  };

  auto header = next("irace-model", 2);
  if (!header || (*header)[1] != "1") return fail("expected 'irace-model 1'");
  ++at;
  auto opts = next("options", 3);
  IraceModelOptions options;
  if (!opts || ((*opts)[1] != "0" && (*opts)[1] != "1") || !parse_real((*opts)[2]))
    return fail("expected 'options ELITIST THRESHOLD'");
  options.elitist = (*opts)[1] == "1";
  options.similarity_threshold = *parse_real((*opts)[2]);
  ++at;
  auto params = next("parameters", 2);
  if (!params || parse_integral((*params)[1]) != space.size())
    return fail("expected 'parameters " + std::to_string(space.size()) + "' for this space");
  ++at;
  auto count = next("elites", 2);
  const auto n_elites = count ? parse_integral((*count)[1]) : std::nullopt;
  if (!n_elites || *n_elites < 0) return fail("expected 'elites COUNT'");
  ++at;

  IraceModel model(std::move(space), options);
  const ParameterSpace& sp = model.space_;
  for (long e = 0; e < *n_elites; ++e) {
    ModelElite elite;
    auto head = next("elite", 3);
    const auto id = head ? parse_integral((*head)[1]) : std::nullopt;
    if (!id) return fail("expected 'elite ID PARENT'");
    elite.id = *id;
    if ((*head)[2] != "NA") {
      const auto parent = parse_integral((*head)[2]);
      if (!parent) return fail("bad parent id");
      elite.parent = *parent;
    }
    ++at;
    auto values = next("values", 1);
    if (!values || static_cast<int>(values->size()) != sp.size() + 1)
      return fail("expected 'values' and " + std::to_string(sp.size()) + " values");
    for (int k = 0; k < sp.size(); ++k) {
      auto v = optional_value((*values)[static_cast<size_t>(k) + 1]);
      if (!v) return fail("bad value for " + sp.parameter(k).name);
      elite.values.push_back(*v);
    }
    ++at;
    std::vector<ModelEntry> entries;
    for (int k = 0; k < sp.size(); ++k) {
      const SpaceParameter& p = sp.parameter(k);
      ModelEntry entry;
      if (p.numerical()) {
        auto tokens = next("n", 3);
        const auto sd = tokens ? parse_real((*tokens)[1]) : std::nullopt;
        const auto last = tokens ? optional_value((*tokens)[2]) : std::nullopt;
        if (!sd || !last) return fail("expected 'n SD LAST' for " + p.name);
        entry.sd = *sd;
        entry.last_value = *last;
      } else {
        auto tokens = next("c", 1);
        if (!tokens || tokens->size() != p.levels.size() + 1)
          return fail("expected 'c' and " + std::to_string(p.levels.size()) + " probabilities for " + p.name);
        for (size_t n = 1; n < tokens->size(); ++n) {
          auto prob = parse_real((*tokens)[n]);
          if (!prob) return fail("bad probability for " + p.name);
          entry.probabilities.push_back(*prob);
        }
      }
      entries.push_back(std::move(entry));
      ++at;
    }
    model.elites_.push_back(std::move(elite));
    model.entries_.push_back(std::move(entries));
  }
  if (at != lines.size()) return fail("unexpected record after the last elite");
  return model;
}

}  // namespace automode
