#include "headless/evaluation_report.h"

#include <algorithm>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/util/number_format.h"
#include "core/version.h"
#include "headless/cli_error.h"
#include "headless/progress_bar.h"
#include "simulation/simulation_options.h"

namespace automode::cli {

double median_of(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : (v[m - 1] + v[m]) / 2;
}

nlohmann::json physics_settings_json(const SimulationOptions& o) {
  return {{"engine", "box2d-2.4.1"},
          {"steps_per_tick", 1},
          {"contact_overlap_m", o.contact_overlap_m},
          {"robot_friction", o.robot_friction},
          {"static_friction", o.static_friction},
          {"clamp_passes", o.clamp_passes},
          {"velocity_iterations", o.velocity_iterations},
          {"position_iterations", o.position_iterations}};
}

std::vector<EvaluationResult> run_seeds(const World& world, const Design& design, uint64_t first_seed, int runs,
                                        int jobs, bool progress, const std::string& label,
                                        const SimulationOptions& options) {
  std::vector<uint64_t> seeds;
  for (int k = 0; k < runs; ++k) seeds.push_back(first_seed + k);
  ProgressBar bar(label, runs);
  auto results = evaluate_seeds(world, design, seeds, jobs > 0 ? jobs : default_jobs(), options,
                                progress ? std::function<void(int)>([&](int done) { bar.update(done); })
                                         : std::function<void(int)>());
  if (progress) bar.finish();
  std::vector<EvaluationResult> out;
  for (auto& r : results) {
    if (!r) throw UsageError(world.task.id + ": " + r.error().message);
    out.push_back(std::move(*r));
  }
  return out;
}

std::string format_evaluation(const TaskDefinition& task, const std::string& design_text, uint64_t first_seed,
                              const std::vector<EvaluationResult>& results, const std::string& format,
                              const std::string& environment, const std::string& profile_json) {
  std::vector<double> scores;
  for (const auto& r : results) scores.push_back(r.score);
  double mean = 0;
  for (double s : scores) mean += s;
  mean = scores.empty() ? 0 : mean / scores.size();
  const double median = median_of(scores);
  const char* direction = task.objective.direction == Direction::Max ? "max" : "min";
  std::ostringstream out;
  if (format == "json") {
    const SimulationOptions options;
    nlohmann::json j;
    j["version"] = kAutomodeVersion;
    j["task"] = task.id;
    j["direction"] = direction;
    j["design"] = design_text;
    j["environment"] = environment;
    if (!profile_json.empty()) j["pseudo_reality_profile"] = nlohmann::json::parse(profile_json);
    j["seed"] = first_seed;
    j["settings"] = {{"ticks", task.ticks()},
                     {"tick_s", task.tick_s},
                     {"robots", task.robot_count},
                     {"physics", physics_settings_json(options)}};
    j["runs"] = nlohmann::json::array();
    for (const auto& r : results) j["runs"].push_back({{"seed", r.seed}, {"score", r.score}, {"flags", r.flags}});
    j["mean"] = mean;
    j["median"] = median;
    out << j.dump(2) << "\n";
  } else if (format == "csv") {
    out << "seed,score,flags\n";
    for (const auto& r : results) {
      std::string flags;
      for (const auto& f : r.flags) flags += (flags.empty() ? "" : ";") + f;
      out << r.seed << "," << format_shortest(r.score) << "," << flags << "\n";
    }
  } else {
    out << "task " << task.id << " (" << direction << "imise), seeds " << first_seed << ".."
        << first_seed + results.size() - 1 << (environment == "simulation" ? "" : ", in " + environment) << "\n";
    out << "design " << design_text << "\n\n";
    char line[256];
    std::snprintf(line, sizeof line, "%8s  %14s  %s\n", "seed", "score", "flags");
    out << line;
    for (const auto& r : results) {
      std::string flags;
      for (const auto& f : r.flags) flags += (flags.empty() ? "" : ",") + f;
      std::snprintf(line, sizeof line, "%8llu  %14.6g  %s\n", static_cast<unsigned long long>(r.seed), r.score,
                    flags.c_str());
      out << line;
    }
    std::snprintf(line, sizeof line, "\nmean %.6g  median %.6g  over %zu runs\n", mean, median, results.size());
    out << line;
  }
  return out.str();
}

}  // namespace automode::cli
