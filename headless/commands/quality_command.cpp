// `automode quality`: the design-quality benchmark of the automatic methods — several independent
// designs per method at one budget, each re-evaluated on fresh seeds, beside the best of N
// uniformly random PFSMs. Resumable: finished designs are reused, unfinished ones resumed.
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/design/parameter_space.h"
#include "experiments/records/design_file.h"
#include "core/util/number_format.h"
#include "core/version.h"
#include "headless/atomic_file.h"
#include "headless/cli_error.h"
#include "headless/command.h"
#include "headless/design_cli.h"
#include "headless/design_input.h"
#include "headless/evaluation_report.h"
#include "simulation/run_evaluator_threads.h"

namespace automode::cli {

namespace {

struct QualityArgs {
  std::string task = "aac", out;
  long budget = 20000;
  int designs = 5, assess = 20, random = 1000, random_runs = 10, jobs = 0;
  std::vector<std::string> methods = {"vanilla", "chocolate", "evostick"};
};

// assessment seeds: a block of its own, far from the design instance seeds' generator
constexpr uint64_t kAssessmentSeed = 1500000001;

double mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return v.empty() ? 0 : s / static_cast<double>(v.size());
}

}  // namespace

void register_quality(CLI::App& app, Action& action) {
  auto* c = app.add_subcommand("quality", "benchmark design quality: independent designs per method, re-evaluated on fresh seeds, vs random PFSMs");
  auto a = std::make_shared<QualityArgs>();
  c->add_option("--task", a->task, "task id or task file");
  c->add_option("--budget", a->budget, "budget of each design");
  c->add_option("--designs", a->designs, "independent designs per method (master seeds 1..K)");
  c->add_option("--assess", a->assess, "fresh seeds per design for the re-evaluation");
  c->add_option("--random", a->random, "uniformly random PFSMs to pick the best of (0: none)");
  c->add_option("--random-runs", a->random_runs, "runs per random PFSM for picking the best");
  c->add_option("--methods", a->methods, "methods to run")->delimiter(',');
  c->add_option("--jobs", a->jobs, "worker threads");
  c->add_option("-o,--out", a->out, "output directory (reused when it exists)")->required();
  c->callback([&action, a] {
    action = [a] {
      make_directory(a->out);
      const TaskDefinition task = load_task(a->task);
      const World world(task);
      const int jobs = a->jobs > 0 ? a->jobs : default_jobs();
      const bool maximise = task.objective.direction == Direction::Max;
      std::string csv = "task,method,design_seed,assessment_seed,score,design\n";
      nlohmann::json summary{{"task", task.id}, {"budget", a->budget}, {"designs", a->designs},
                             {"assessment_seeds", a->assess}, {"version", kAutomodeVersion}, {"methods", nlohmann::json::object()}};
      auto assess = [&](const std::string& label, const std::string& design_text, int design_seed) {
        auto parsed = parse_design(design_text);
        if (!parsed) throw UsageError(label + ": " + parsed.error().message);
        auto results = run_seeds(world, *parsed, kAssessmentSeed, a->assess, jobs, false, label);
        std::vector<double> scores;
        for (const auto& r : results) {
          scores.push_back(r.score);
          csv += task.id + "," + label + "," + std::to_string(design_seed) + "," + std::to_string(r.seed) + "," +
                 format_shortest(r.score) + ",\"" + design_text + "\"\n";
        }
        return scores;
      };
      for (const std::string& method : a->methods) {
        std::vector<double> design_means, all;
        for (int k = 1; k <= a->designs; ++k) {
          DesignArgs d;
          d.method = method;
          d.task = a->task;
          d.budget = a->budget;
          d.seed = static_cast<uint64_t>(k);
          d.quiet = true;
          const std::string dir = a->out + "/" + method + "-" + std::to_string(k);
          if (std::filesystem::exists(dir + "/settings.json")) {
            d = DesignArgs{};  // resume: every setting comes from the directory
            d.resume = dir;
            d.quiet = true;
          } else {
            d.out = dir;
          }
          d.jobs = jobs;
          std::cerr << "quality: " << method << " design " << k << "/" << a->designs << "\n";
          DesignJob job = open_design_job(d);
          if (!job.finished()) run_design_job(job, jobs, true, nullptr);
          auto best = load_design_file(dir + "/design.json");  // on a resume, the directory is the user's
          if (!best) throw UsageError(best.error().message);
          const std::string text = best->text;
          const auto scores = assess(method, text, k);
          design_means.push_back(mean(scores));
          all.insert(all.end(), scores.begin(), scores.end());
        }
        summary["methods"][method] = {{"design_means", design_means}, {"mean", mean(all)}, {"median", median_of(all)}};
      }
      if (a->random > 0) {
        // the best of N uniform PFSMs, picked on its own seeds, then assessed like the designs
        const ParameterSpace space = ParameterSpace::pfsm();
        RandomStream rng(20000001, StreamKind::Design, 9);
        ThreadedRunEvaluator threads(world, jobs);
        std::vector<RunRequest> batch;
        std::vector<std::string> designs;
        for (int i = 0; i < a->random; ++i) {
          designs.push_back(space.to_fsm_string(space.sample_uniform(rng)));
          for (int r = 0; r < a->random_runs; ++r)
            batch.push_back({i, designs.back(), static_cast<uint64_t>(1700000001 + r), 0, r + 1, r + 1, "random"});
        }
        std::cerr << "quality: " << a->random << " random PFSMs x " << a->random_runs << " runs\n";
        const auto outcomes = threads.run(batch);
        int best = 0;
        double best_cost = 1e300;
        for (int i = 0; i < a->random; ++i) {
          double c = 0;
          for (int r = 0; r < a->random_runs; ++r) c += outcomes[static_cast<size_t>(i * a->random_runs + r)].cost;
          if (c < best_cost) { best_cost = c; best = i; }
        }
        const auto scores = assess("random-best", designs[static_cast<size_t>(best)], 0);
        summary["methods"]["random-best"] = {{"design", designs[static_cast<size_t>(best)]}, {"mean", mean(scores)},
                                             {"median", median_of(scores)}, {"picked_from", a->random}};
      }
      write_file_atomically(a->out + "/quality.csv", csv);
      write_file_atomically(a->out + "/quality.json", summary.dump(2) + "\n");
      std::cout << "task " << task.id << " (" << (maximise ? "max" : "min") << "), budget " << a->budget << ", "
                << a->designs << " designs per method, " << a->assess << " fresh seeds each\n";
      for (const auto& [method, m] : summary["methods"].items())
        std::cout << "  " << method << ": mean " << format_shortest(m["mean"].get<double>()) << ", median "
                  << format_shortest(m["median"].get<double>()) << "\n";
      std::cout << "wrote " << a->out << "/quality.csv and quality.json\n";
      return kExitOk;
    };
  });
}

}  // namespace automode::cli
