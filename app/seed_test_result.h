#pragma once
/// What a test of a design on N seeds gives: per-seed scores in seed order and their summary.
#include <QMetaType>
#include <QString>
#include <cstdint>
#include <vector>

namespace automode::studio {

struct SeedFailure {
  quint64 seed = 0;
  QString message;
};

struct SeedTestResult {
  QString design;                 ///< the design's text as tested
  QString design_name;            ///< what the user calls it (file name), empty if unnamed
  QString task_id;
  bool maximise = true;           ///< the task's objective: false for a lower-is-better task
  std::vector<quint64> seeds;     ///< first_seed, first_seed + 1, …
  std::vector<double> scores;     ///< F per seed, same order; NaN where the run failed
  double mean = 0;                ///< over the runs that did not fail (NaN if none)
  double median = 0;              ///< idem
  double wall_seconds = 0;
  std::vector<SeedFailure> failures;
  bool cancelled = false;         ///< true when cancel() cut the test short (seeds holds only those run)

  /// scores of the runs that did not fail, in seed order
  std::vector<double> valid_scores() const;
};

/// "fig2.fsm", or for an unnamed design a short form of it: an FSM's states' behaviours
/// ("attraction, stop"), "EvoStick network", else the text's start; at most `max_chars` characters.
QString design_label(const QString& name, const QString& design, int max_chars = 40);

/// "seeds 1–10", "seed 4", "seeds 5–7 (cancelled after 3)".
QString seeds_label(const SeedTestResult& result);

/// Mean and median of `values`; NaN for an empty list.
double mean_of(const std::vector<double>& values);
double median_of(std::vector<double> values);

}  // namespace automode::studio

Q_DECLARE_METATYPE(automode::studio::SeedTestResult)
