#include "core/design/irace_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>
#include <string>
#include <vector>

#include "core/fsm/fsm_reader.h"
#include "core/statistics/distributions.h"

namespace automode {
namespace {

constexpr std::optional<double> NA = std::nullopt;

// the §9 demo: x ∈ [−5, 5], k ∈ [1, 10], c ∈ {a, b, c}, z ∈ [0, 1] active when c = a; d = 4
ParameterSpace demo_space() {
  std::vector<SpaceParameter> p(4);
  p[0] = {"x", "--x", SpaceParameterType::Real, {}, -5, 5, {}, {}};
  p[1] = {"k", "--k", SpaceParameterType::Integer, {}, 1, 10, {}, {}};
  p[2] = {"c", "--c", SpaceParameterType::Categorical, {"a", "b", "c"}, 0, 0, {}, {}};
  p[3] = {"z", "--z", SpaceParameterType::Real, {}, 0, 1, {}, {ConditionOp::Equal, 2, {0}}};
  return ParameterSpace(std::move(p));
}

// n ∈ [1, 4], t ∈ [0, n − 2] active when n > 1: the dependent domain alone
ParameterSpace dependent_space() {
  std::vector<SpaceParameter> p(2);
  p[0] = {"n", "--n", SpaceParameterType::Integer, {}, 1, 4, {}, {}};
  p[1] = {"t", "--t", SpaceParameterType::Integer, {}, 0, 2, DependentBound{0, -2}, {ConditionOp::Greater, 0, {1}}};
  return ParameterSpace(std::move(p));
}

ModelElite elite(int64_t id, Configuration values, std::optional<int64_t> parent = std::nullopt) {
  return ModelElite{id, std::move(values), parent};
}

bool at_most_two_decimals(double v) { return std::fabs(v * 100 - std::round(v * 100)) < 1e-6; }

TEST(IraceModel, InitialEntries) {
  IraceModel model(demo_space());
  EXPECT_EQ(model.initial_entry(0).sd, 5);
  EXPECT_EQ(model.initial_entry(1).sd, 4.5);
  EXPECT_EQ(model.initial_entry(2).probabilities, (std::vector<double>{1.0 / 3, 1.0 / 3, 1.0 / 3}));
  IraceModel dependent(dependent_space());
  EXPECT_EQ(dependent.initial_entry(1).sd, 0.5);
}

TEST(IraceModel, ReferenceNumbersOfTheDemo) {
  // design-methods.md §9: iteration 2 of N_iter = 4, N_new = 18, d = 4
  IraceModel model(demo_space());
  ASSERT_EQ(model.space().d(), 4);
  model.set_elites({elite(1, {1.25, 3, 1, NA})});
  model.update(2, 4, 18);
  EXPECT_NEAR(model.entry(1, 0).sd, 2.427459, 1e-6);
  EXPECT_NEAR(model.entry(1, 1).sd, 2.184713, 1e-6);
  const auto& p = model.entry(1, 2).probabilities;
  ASSERT_EQ(p.size(), 3u);
  EXPECT_NEAR(p[0], 0.25, 1e-12);
  EXPECT_NEAR(p[1], 0.50, 1e-12);
  EXPECT_NEAR(p[2], 0.25, 1e-12);
  // irace 3.5 shrinks an inactive numerical parameter too
  EXPECT_NEAR(model.entry(1, 3).sd, 0.5 * std::pow(1.0 / 18, 0.25), 1e-12);
  // an explicit d overrides the space's
  IraceModel other(demo_space());
  other.set_elites({elite(1, {1.25, 3, 1, NA})});
  other.update(2, 4, 18, 133);
  EXPECT_NEAR(other.entry(1, 0).sd, 5 * std::pow(1.0 / 18, 1.0 / 133), 1e-12);
}

TEST(IraceModel, InactiveCategoricalIsUnchanged) {
  const auto space = ParameterSpace::pfsm();
  auto config = space.from_pfsm(read_fsm("--nstates 1 --s0 0 --rwm0 20")->fsm);
  ASSERT_TRUE(config.ok());
  IraceModel model(space);
  model.set_elites({elite(9, *config)});
  model.update(3, 9, 1015);
  const int s0 = *space.find("S0"), s1 = *space.find("S1"), rwm1 = *space.find("RWM1");
  EXPECT_EQ(model.entry(9, s1).probabilities, model.initial_entry(s1).probabilities);
  EXPECT_NEAR(model.entry(9, s0).probabilities[0], (1.0 / 6) * (1 - 2.0 / 9) + 2.0 / 9, 1e-12);
  EXPECT_NEAR(model.entry(9, rwm1).sd, 49.5 * std::pow(1.0 / 1015, 1.0 / 133), 1e-9);
}

TEST(IraceModel, ElitistCapOnCategoricals) {
  IraceModel model(demo_space(), IraceModelOptions{.elitist = true});
  model.set_elites({elite(1, {0, 1, 1, NA})});
  model.update(4, 4, 10);
  const double cap = std::pow(0.2, 0.25);
  const double low = (1.0 / 3) * 0.25;  // 1/12
  const auto& p = model.entry(1, 2).probabilities;
  EXPECT_NEAR(p[1], cap / (cap + 2 * low), 1e-12);
  EXPECT_NEAR(p[0], low / (cap + 2 * low), 1e-12);
  // without the option, no cap
  IraceModel plain(demo_space());
  plain.set_elites({elite(1, {0, 1, 1, NA})});
  plain.update(4, 4, 10);
  EXPECT_NEAR(plain.entry(1, 2).probabilities[1], 0.75 + low, 1e-12);
}

TEST(IraceModel, NewElitesCopyTheirParentsEntries) {
  IraceModel model(demo_space());
  model.set_elites({elite(1, {1, 3, 0, 0.3}), elite(2, {2, 4, 1, NA})});
  model.update(2, 4, 18);
  // 3 was sampled from 1, 4 is a uniform sample, 2 stays
  model.set_elites({elite(3, {1.5, 3, 1, NA}, 1), elite(2, {2, 4, 1, NA}), elite(4, {0, 1, 2, NA})});
  EXPECT_FALSE(model.has_entries(1));
  EXPECT_EQ(model.entry(3, 0).sd, model.entry(2, 0).sd);
  EXPECT_NEAR(model.entry(3, 0).sd, 2.427459, 1e-6);
  EXPECT_EQ(model.entry(4, 0).sd, 5);
  EXPECT_NEAR(model.entry(3, 2).probabilities[0], 0.5, 1e-12);  // the parent's vector
  // the lineage's last active values
  EXPECT_EQ(model.entry(3, 0).last_value, 1.5);
  EXPECT_EQ(model.entry(3, 3).last_value, 0.3);
  EXPECT_EQ(model.entry(2, 3).last_value, NA);
  EXPECT_EQ(model.entry(4, 3).last_value, NA);
}

TEST(IraceModel, ParentsChosenByRankWeights) {
  IraceModel model(demo_space());
  model.set_elites({elite(10, {0, 1, 1, NA}), elite(20, {0, 1, 1, NA}), elite(30, {0, 1, 1, NA})});
  RandomStream rng(5, StreamKind::Pseudo, 0);
  std::map<int64_t, int> counts;
  const int n = 60000;
  for (int i = 0; i < n; ++i) ++counts[model.choose_parent(rng)];
  EXPECT_NEAR(counts[10] / double(n), 3.0 / 6, 0.01);
  EXPECT_NEAR(counts[20] / double(n), 2.0 / 6, 0.01);
  EXPECT_NEAR(counts[30] / double(n), 1.0 / 6, 0.01);
}

TEST(IraceModel, SamplesStayInsideTheDemoSpace) {
  IraceModel model(demo_space());
  model.set_elites({elite(1, {4.9, 10, 0, 0.99}), elite(2, {-5, 1, 2, NA})});
  model.update(2, 4, 18);
  RandomStream rng(1, StreamKind::Pseudo, 0);
  for (const auto& s : model.sample(5000, rng)) {
    ASSERT_TRUE(model.space().contains(s.values)) << model.space().validate(s.values).front();
    EXPECT_TRUE(at_most_two_decimals(*s.values[0]));
    if (s.values[3]) {
      EXPECT_TRUE(at_most_two_decimals(*s.values[3]));
    }
    EXPECT_TRUE(s.parent == 1 || s.parent == 2);
  }
}

TEST(IraceModel, SamplesStayInsideThePfsmSpaceAndParse) {
  const auto space = ParameterSpace::pfsm();
  RandomStream rng(2, StreamKind::Pseudo, 0);
  IraceModel model(space);
  std::vector<ModelElite> elites;
  for (int e = 0; e < 9; ++e) elites.push_back(elite(e, space.sample_uniform(rng)));
  model.set_elites(elites);
  for (int j = 2; j <= 9; ++j) {
    model.update(j, 9, 1015);
    for (const auto& s : model.sample(300, rng)) {
      ASSERT_TRUE(space.contains(s.values)) << space.validate(s.values).front();
      auto read = read_fsm(space.to_fsm_string(s.values));
      ASSERT_TRUE(read.ok()) << read.error().message;
      for (int k = 0; k < space.size(); ++k) {
        if (s.values[static_cast<size_t>(k)] && space.parameter(k).type == SpaceParameterType::Real) {
          EXPECT_TRUE(at_most_two_decimals(*s.values[static_cast<size_t>(k)]));
        }
      }
    }
  }
}

TEST(IraceModel, SmallSdConcentratesOnTheParentAndKeepsIntegerLevels) {
  IraceModel model(demo_space());
  model.set_elites({elite(1, {2.5, 10, 1, NA})});
  for (int j = 2; j <= 5; ++j) model.update(j, 5, 1000);  // sd = sd0 / 1000
  RandomStream rng(4, StreamKind::Pseudo, 0);
  for (int n = 0; n < 2000; ++n) {
    const auto s = model.sample_from(1, rng);
    EXPECT_NEAR(*s.values[0], 2.5, 0.05);
    // N(10 + 0.5, sd²) on [1, 11): the elite's own level, not half of it below
    EXPECT_EQ(*s.values[1], 10);
  }
  model.set_elites({elite(1, {2.5, 1, 1, NA})});
  for (int n = 0; n < 500; ++n) EXPECT_EQ(*model.sample_from(1, rng).values[1], 1);
}

TEST(IraceModel, IntegerLevelsAreSymmetricAroundTheParent) {
  IraceModel model(demo_space());
  model.set_elites({elite(1, {0, 5, 1, NA})});
  model.update(2, 4, 18);
  RandomStream rng(8, StreamKind::Pseudo, 0);
  std::map<int, int> counts;
  for (int n = 0; n < 40000; ++n) ++counts[static_cast<int>(*model.sample_from(1, rng).values[1])];
  // N(5.5, sd²): levels 4 and 6 are equally far from the centre of level 5
  EXPECT_GT(counts[5], counts[3]);
  EXPECT_GT(counts[5], counts[8]);
  EXPECT_NEAR(counts[4], counts[6], 800);
}

TEST(IraceModel, DependentDomainFollowsTheChildsBounds) {
  // n wide open, t pinned: t follows min(parent t, ub) level by level
  const std::string text =
      "irace-model 1\noptions 0 0.01\nparameters 2\nelites 1\nelite 1 NA\nvalues 4 2\nn 10 4\nn 1e-06 2\n";
  auto model = IraceModel::deserialize(dependent_space(), text);
  ASSERT_TRUE(model.ok()) << model.error().message;
  RandomStream rng(6, StreamKind::Pseudo, 0);
  std::map<int, int> seen;
  for (int i = 0; i < 3000; ++i) {
    const auto s = model->sample_from(1, rng);
    const int n = static_cast<int>(*s.values[0]);
    ++seen[n];
    if (n == 1) {
      EXPECT_FALSE(s.values[1].has_value());
      continue;
    }
    EXPECT_EQ(*s.values[1], n - 2) << "n = " << n;
  }
  EXPECT_EQ(seen.size(), 4u);
}

TEST(IraceModel, InactiveParentUsesTheLastValueOrSamplesUniformly) {
  IraceModel model(demo_space());
  model.set_elites({elite(1, {0, 5, 0, 0.3})});
  model.set_elites({elite(2, {0, 5, 1, NA}, 1), elite(3, {0, 5, 1, NA})});
  for (int j = 2; j <= 5; ++j) model.update(j, 5, 1000);
  RandomStream rng(12, StreamKind::Pseudo, 0);
  int with_z = 0;
  double lo = 1, hi = 0;
  for (int n = 0; n < 20000; ++n) {
    const auto a = model.sample_from(2, rng);
    if (a.values[3]) {
      ++with_z;
      EXPECT_NEAR(*a.values[3], 0.3, 0.01);
    }
    const auto b = model.sample_from(3, rng);
    if (b.values[3]) {
      lo = std::min(lo, *b.values[3]);
      hi = std::max(hi, *b.values[3]);
    }
  }
  EXPECT_GT(with_z, 0);
  EXPECT_LT(lo, 0.05);
  EXPECT_GT(hi, 0.95);
}

TEST(IraceModel, SoftRestartFormulas) {
  IraceModel model(demo_space());
  model.set_elites({elite(1, {0, 5, 1, NA})});
  model.update(2, 4, 18);
  model.soft_restart(std::vector<int64_t>{1}, 18);
  const auto& p = model.entry(1, 2).probabilities;
  EXPECT_NEAR(p[0], 0.275 / 1.05, 1e-12);
  EXPECT_NEAR(p[1], 0.5 / 1.05, 1e-12);
  // sd·N^(2/d) = 10.3 is above sd0·(1/N)^(1/d) = 2.427459
  EXPECT_NEAR(model.entry(1, 0).sd, 2.427459, 1e-6);
  for (int j = 3; j <= 5; ++j) model.update(j, 9, 18);
  // three more shrinks: sd = 5/18, and 5/18 · 18^(1/2) < 2.427459
  model.soft_restart(std::vector<int64_t>{1}, 18);
  EXPECT_NEAR(model.entry(1, 0).sd, 5.0 / 18 * std::sqrt(18.0), 1e-9);
  EXPECT_NEAR(model.entry(1, 0).sd, 1.178511, 1e-6);
  // unknown ids are ignored
  model.soft_restart(std::vector<int64_t>{42}, 18);
}

TEST(IraceModel, RestartIdsFindSimilarPairs) {
  IraceModel model(demo_space());
  model.set_elites({elite(1, {1.0, 3, 1, NA}), elite(2, {-4.0, 9, 2, NA})});
  std::vector<ModelSample> fresh{{{1.05, 3, 1, NA}, 2}, {{3.0, 7, 0, 0.5}, 1}};
  EXPECT_EQ(model.restart_ids(fresh), (std::vector<int64_t>{1, 2}));  // elite 1 itself, the first's parent 2
  fresh[0].values[0] = 1.2;                                           // 0.2/10 > 0.01
  EXPECT_TRUE(model.restart_ids(fresh).empty());
  fresh[0].values = {1.0, 3, 0, NA};  // one NA against 0.5 in the other fresh one: not similar
  fresh[1].values = {1.0, 3, 0, 0.5};
  EXPECT_TRUE(model.restart_ids(fresh).empty());
}

TEST(IraceModel, ConvergedModelTriggersRestartAndRestartWidens) {
  const auto space = ParameterSpace::pfsm();
  RandomStream rng(17, StreamKind::Pseudo, 0);
  IraceModel model(space);
  model.set_elites({elite(1, space.sample_uniform(rng)), elite(2, space.sample_uniform(rng))});
  for (int j = 2; j <= 4; ++j) model.update(j, 4, 1000, 1);  // d = 1: sd ← sd/1000
  const auto fresh = model.sample(1022, rng);
  const auto ids = model.restart_ids(fresh);
  ASSERT_FALSE(ids.empty());
  const int ns = *space.find("NumStates");
  const double before = model.entry(ids.front(), ns).sd;
  model.soft_restart(ids, 1022);
  EXPECT_NEAR(model.entry(ids.front(), ns).sd, std::min(before * std::pow(1022.0, 2.0 / 133), 1.5 * std::pow(1.0 / 1022, 1.0 / 133)),
              1e-12);
  EXPECT_GT(model.entry(ids.front(), ns).sd, before);
}

TEST(IraceModel, SamplingIsDeterministic) {
  IraceModel model(ParameterSpace::pfsm());
  RandomStream seed_rng(3, StreamKind::Pseudo, 0);
  model.set_elites({elite(1, model.space().sample_uniform(seed_rng)), elite(2, model.space().sample_uniform(seed_rng))});
  model.update(2, 9, 1022);
  RandomStream a(9, StreamKind::Pseudo, 0), b(9, StreamKind::Pseudo, 0);
  for (int n = 0; n < 200; ++n) {
    const auto x = model.sample(a), y = model.sample(b);
    EXPECT_EQ(x.values, y.values);
    EXPECT_EQ(x.parent, y.parent);
  }
}

TEST(IraceModel, SerializeRoundTrips) {
  const auto space = ParameterSpace::pfsm();
  RandomStream rng(13, StreamKind::Pseudo, 0);
  IraceModel model(space, IraceModelOptions{.elitist = true});
  model.set_elites({elite(5, space.sample_uniform(rng)), elite(7, space.sample_uniform(rng), 5)});
  model.update(2, 9, 1022);
  model.soft_restart(std::vector<int64_t>{7}, 1022);
  const std::string text = model.serialize();
  auto back = IraceModel::deserialize(space, text);
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(back->serialize(), text);
  EXPECT_TRUE(back->options().elitist);
  ASSERT_EQ(back->elites().size(), 2u);
  EXPECT_EQ(back->elites()[1].parent, 5);
  for (int k = 0; k < space.size(); ++k) EXPECT_EQ(back->entry(7, k), model.entry(7, k));
  RandomStream a(1, StreamKind::Pseudo, 0), b(1, StreamKind::Pseudo, 0);
  EXPECT_EQ(model.sample(a).values, back->sample(b).values);
}

TEST(IraceModel, DeserializeRefusesBadText) {
  IraceModel model(demo_space());
  model.set_elites({elite(1, {1.0, 3, 1, NA})});
  const std::string text = model.serialize();
  EXPECT_FALSE(IraceModel::deserialize(ParameterSpace::pfsm(), text).ok());  // another space
  EXPECT_FALSE(IraceModel::deserialize(demo_space(), "").ok());
  EXPECT_FALSE(IraceModel::deserialize(demo_space(), text + "extra 1\n").ok());
  std::string broken = text;
  broken.replace(broken.find("values"), 6, "valuez");
  auto error = IraceModel::deserialize(demo_space(), broken);
  ASSERT_FALSE(error.ok());
  EXPECT_NE(error.error().message.find("record 6"), std::string::npos) << error.error().message;
}

TEST(IraceModel, TruncatedNormalMomentsInBothRegimes) {
  RandomStream rng(21, StreamKind::Pseudo, 0);
  auto mean_of = [&](double mu, double sigma, double a, double b) {
    double sum = 0;
    const int n = 200000;
    for (int i = 0; i < n; ++i) {
      const double x = truncated_normal(mu, sigma, a, b, rng);
      EXPECT_GE(x, a);
      EXPECT_LE(x, b);
      sum += x;
    }
    return sum / n;
  };
  auto phi = [](double x) { return std::exp(-x * x / 2) / std::sqrt(2 * std::numbers::pi); };
  // half normal: E = sqrt(2/π)
  EXPECT_NEAR(mean_of(0, 1, 0, 40), std::sqrt(2 / std::numbers::pi), 0.005);
  // inverse CDF on the upper side, mirrored: N(0, 1) on [2, 3]
  const double m23 = (phi(2) - phi(3)) / (normal_cdf(3) - normal_cdf(2));
  EXPECT_NEAR(mean_of(0, 1, 2, 3), m23, 0.003);
  EXPECT_NEAR(mean_of(0, 1, -3, -2), -m23, 0.003);
  // Robert, exponential proposal: tail beyond 7 sd, E = φ(7)/Q(7)
  const double tail7 = phi(7) / (0.5 * std::erfc(7 / std::numbers::sqrt2));
  EXPECT_NEAR(mean_of(0, 1, 7, 50), tail7, 0.003);
  EXPECT_NEAR(mean_of(10, 2, -10, -4), 10 - 2 * tail7, 0.006);
  // Robert, uniform proposal on a narrow far interval
  const double narrow = mean_of(0, 1, 8, 8.05);
  EXPECT_GT(narrow, 8);
  EXPECT_LT(narrow, 8.025);
  // degenerate inputs
  EXPECT_EQ(truncated_normal(3, 0, 0, 1, rng), 1);
  EXPECT_EQ(truncated_normal(0.5, 1, 2, 2, rng), 2);
}

}  // namespace
}  // namespace automode
