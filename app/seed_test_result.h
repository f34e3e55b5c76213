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
  QString task_id;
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

/// Mean and median of `values`; NaN for an empty list.
double mean_of(const std::vector<double>& values);
double median_of(std::vector<double> values);

}  // namespace automode::studio

Q_DECLARE_METATYPE(automode::studio::SeedTestResult)
