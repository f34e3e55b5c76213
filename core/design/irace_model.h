#pragma once
/// irace's probabilistic model for Iterated F-Race (design-methods.md §6.2–§6.5): one entry per
/// elite and parameter (categorical probabilities or a numerical sd, plus the lineage's last active
/// value), its update, sampling from a parent elite with truncated normals, and the soft restart.
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/design/parameter_space.h"
#include "core/random/random_stream.h"
#include "core/util/expected.h"

namespace automode {

/// N(mu, sigma²) truncated to [a, b]: inverse CDF (Boost.Math's Φ and Φ⁻¹), or Robert's (1995)
/// rejection when the interval lies more than 6 sd from the mean; draws only rng.uniform().
double truncated_normal(double mu, double sigma, double a, double b, RandomStream& rng);

/// Model settings; the defaults are the studio's Chocolate (non-elitist, threshold 10^−digits).
struct IraceModelOptions {
  bool elitist = false;                ///< §7.1: cap categorical probabilities at 0.2^(1/d)
  double similarity_threshold = 0.01;  ///< §6.5 soft-restart threshold
};

/// An elite handed to the model, with the elite it was sampled from (none for uniform samples).
struct ModelElite {
  int64_t id = 0;
  Configuration values;
  std::optional<int64_t> parent;
};

/// A candidate drawn from the model and the elite it was drawn from.
struct ModelSample {
  Configuration values;
  int64_t parent = 0;
};

/// One elite's model entry for one parameter.
struct ModelEntry {
  std::vector<double> probabilities;  ///< categorical: one per level
  double sd = 0;                      ///< numerical: sd (normalised to [0, 1) for a dependent domain)
  std::optional<double> last_value;   ///< numerical: last active value in the elite's lineage
  bool operator==(const ModelEntry&) const = default;
};

/// The model over the current elites of a Chocolate run; serialisable for checkpoints.
class IraceModel {
 public:
  explicit IraceModel(ParameterSpace space, IraceModelOptions options = {});

  /// the space the model samples (a copy of the one given)
  const ParameterSpace& space() const { return space_; }
  const IraceModelOptions& options() const { return options_; }

  /// Replaces the elites, best first. A modelled id keeps its entries; a new id copies its parent's
  /// (§6.3), or gets the initial entries (§6.2) when the parent has none; other ids are dropped.
  void set_elites(std::vector<ModelElite> ranked);
  /// the current elites, best first
  std::span<const ModelElite> elites() const { return elites_; }
  /// whether `id` is a modelled elite
  bool has_entries(int64_t id) const { return find(id) >= 0; }
  /// entry of elite `id` for parameter `index`; the id must be modelled
  const ModelEntry& entry(int64_t id, int index) const;

  /// §6.3 at the start of iteration `iteration` ≥ 2 of `n_iter`, with `n_new` new candidates;
  /// `d` defaults to the space's number of non-fixed parameters
  void update(int iteration, int n_iter, int n_new, std::optional<int> d = std::nullopt);

  /// §6.4 step 1: elite of rank r with probability (E − r + 1)/(E(E + 1)/2)
  int64_t choose_parent(RandomStream& rng) const;
  /// §6.4 step 2: one candidate from elite `parent`
  ModelSample sample_from(int64_t parent, RandomStream& rng) const;
  /// a parent by weight, then a candidate from it
  ModelSample sample(RandomStream& rng) const;
  /// `count` candidates, each from a parent chosen by weight
  std::vector<ModelSample> sample(int count, RandomStream& rng) const;

  /// §6.5: the model ids to restart, one per candidate of a similar pair among elites ∪ fresh
  /// (an elite itself, a fresh candidate's parent); empty when no pair is similar
  std::vector<int64_t> restart_ids(std::span<const ModelSample> fresh) const;
  /// §6.5: restarts the entries of these ids
  void soft_restart(std::span<const int64_t> ids, int n_new, std::optional<int> d = std::nullopt);

  /// initial entry (§6.2) of parameter `index`, with no last value
  ModelEntry initial_entry(int index) const;

  /// plain text, one line per record, reals in shortest round-trip form
  std::string serialize() const;
  /// reads serialize()'s text back for the same space; an error names the line
  static Expected<IraceModel> deserialize(ParameterSpace space, std::string_view text);

 private:
  int find(int64_t id) const;
  int dimension(std::optional<int> d) const;
  double draw_numerical(int index, const ModelEntry& entry, std::optional<double> parent_value,
                        const Configuration& child, RandomStream& rng) const;

  ParameterSpace space_;
  IraceModelOptions options_;
  std::vector<ModelElite> elites_;
  std::vector<std::vector<ModelEntry>> entries_;  // per elite, per parameter
};

}  // namespace automode
