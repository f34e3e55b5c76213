#include "experiments/study/run_schedule.h"

#include <fstream>
#include <iterator>
#include <numeric>
#include <unordered_map>
#include <unordered_set>

#include "core/design/instance_list.h"
#include "experiments/design/run_ledger.h"
#include "core/random/random_stream.h"
#include "core/util/fnv1a.h"
#include "core/util/number_format.h"
#include "core/util/text_file.h"

namespace automode {

namespace {

constexpr int64_t kSeedRange = (1LL << 31) - 1;  // seeds in [1, 2³¹ − 1], as the CLI takes them

uint64_t draw_seed(RandomStream& rng) { return 1 + static_cast<uint64_t>(rng.below(kSeedRange)); }

uint64_t pair_index(const std::string& a, const std::string& b) { return fnv1a64(a + '\x1f' + b); }

}  // namespace

uint64_t study_design_seed(const Study& study, const std::string& method, const std::string& task) {
  RandomStream rng(study.seed, StreamKind::StudyDesign, pair_index(method, task));
  return draw_seed(rng);
}

std::map<std::string, std::vector<uint64_t>> study_assessment_seeds(const Study& study) {
  const int runs = study.assessment.runs;
  std::map<std::string, RandomStream> streams;
  std::map<std::string, std::vector<uint64_t>> seeds;
  std::unordered_set<uint64_t> taken;  // every seed drawn so far, kept or rejected: never drawn twice
  for (const StudyTask& t : study.tasks) streams.emplace(t.key, RandomStream(study.seed, StreamKind::Assessment, fnv1a64(t.key)));
  // the instance seeds each of the study's own designs can use: the first `budget` of its list
  struct Bound {
    uint64_t master;
    long count;
  };
  std::vector<Bound> designs;
  for (const StudyMethod& m : study.methods)
    if (m.automatic() && !m.reused)
      for (const StudyTask& t : study.tasks) designs.push_back({study_design_seed(study, m.name, t.key), m.budget.at(t.key)});

  bool clean = false;
  while (!clean) {
    // fill every task's list in study order, then reject whatever a design can reach, and refill
    for (const StudyTask& t : study.tasks) {
      auto& list = seeds[t.key];
      RandomStream& rng = streams.at(t.key);
      while (static_cast<int>(list.size()) < runs) {
        const uint64_t s = draw_seed(rng);
        if (taken.insert(s).second) list.push_back(s);
      }
    }
    std::unordered_set<uint64_t> fresh;
    for (const auto& [task, list] : seeds) fresh.insert(list.begin(), list.end());
    std::unordered_set<uint64_t> clash;
    for (const Bound& d : designs) {
      InstanceList instances(d.master);
      for (long i = 1; i <= d.count; ++i)
        if (fresh.count(instances.seed(static_cast<int>(i)))) clash.insert(instances.seed(static_cast<int>(i)));
    }
    clean = clash.empty();
    for (auto& [task, list] : seeds)
      std::erase_if(list, [&](uint64_t s) { return clash.count(s) > 0; });
  }
  return seeds;
}

std::vector<ScheduledRun> build_schedule(const Study& study) {
  const auto seeds = study_assessment_seeds(study);
  const int runs = study.assessment.runs;
  const int methods = static_cast<int>(study.methods.size());
  std::vector<ScheduledRun> out;
  int order = 0;
  for (const StudyTask& t : study.tasks) {
    const auto& s = seeds.at(t.key);
    for (const std::string& env : study.assessment.environments) {
      // one stream per (task, environment): adding an environment leaves the others' order alone
      RandomStream rng(study.seed, StreamKind::Schedule, pair_index(t.key, env));
      if (study.assessment.order == "rounds") {
        for (int r = 1; r <= runs; ++r) {
          std::vector<int> perm(methods);
          std::iota(perm.begin(), perm.end(), 0);
          rng.shuffle(perm.data(), methods);
          for (int m : perm) out.push_back({++order, t.key, env, r, study.methods[m].name, r, s[r - 1]});
        }
      } else {
        std::vector<std::pair<int, int>> all;  // (method, run index)
        for (int r = 1; r <= runs; ++r)
          for (int m = 0; m < methods; ++m) all.emplace_back(m, r);
        rng.shuffle(all.data(), static_cast<int>(all.size()));
        for (auto [m, r] : all) out.push_back({++order, t.key, env, 0, study.methods[m].name, r, s[r - 1]});
      }
    }
  }
  return out;
}

Expected<std::set<uint64_t>> read_ledger_seeds(const std::string& path) {
  auto text = read_text_file(path, path + ": cannot read the design's run ledger");
  if (!text) return text.error();
  // the seeds only: the design job verifies the rows' checks when it resumes
  auto ledger = parse_ledger(*text, path, std::nullopt);
  if (!ledger) return ledger.error();
  std::set<uint64_t> seeds;
  for (const auto& [key, outcomes] : ledger->runs) seeds.insert(key.second);
  return seeds;
}

std::vector<StudyIssue> check_seed_disjointness(const std::vector<ScheduledRun>& schedule, const std::vector<DesignSeeds>& designs) {
  std::unordered_map<uint64_t, const ScheduledRun*> assessment;
  for (const ScheduledRun& r : schedule) assessment.emplace(r.seed, &r);
  std::vector<StudyIssue> issues;
  for (const DesignSeeds& d : designs) {
    int clashes = 0;
    const ScheduledRun* first = nullptr;
    uint64_t first_seed = 0;
    for (uint64_t s : d.seeds) {
      auto it = assessment.find(s);
      if (it == assessment.end()) continue;
      if (!clashes++) {
        first = it->second;
        first_seed = s;
      }
    }
    if (clashes)
      issues.push_back({true, "seed",
                        "assessment seed " + std::to_string(first_seed) + " (task " + first->task + ", run " + std::to_string(first->run_index) +
                            ") is also a seed of the design " + d.label + " (" + d.path + ")" +
                            (clashes > 1 ? ", and " + std::to_string(clashes - 1) + " more" : "") +
                            ": assessment seeds are disjoint from every design's seeds (check 6); choose another study seed"});
  }
  return issues;
}

}  // namespace automode
