#include "simulation/evaluation.h"

#include <gtest/gtest.h>

#include "core/fsm/fsm_reader.h"
#include "test_worlds.h"

namespace automode {
namespace {

const char* kF4 =
    "--nstates 4 --s0 0 --rwm0 20 --n0 2 --n0x0 0 --c0x0 0 --p0x0 0.9 --n0x1 1 --c0x1 3 --p0x1 3 --w0x1 2.5 --s1 1 "
    "--n1 1 --n1x0 0 --c1x0 5 --p1x0 0.02 --s2 4 --att2 3 --n2 1 --n2x0 2 --c2x0 4 --p2x0 2 --w2x0 5 --s3 3 --n3 2 "
    "--n3x0 1 --c3x0 0 --p3x0 1 --n3x1 0 --c3x1 2 --p3x1 0.5";

Design f4() {
  auto r = read_fsm(kF4);
  EXPECT_TRUE(r.ok());
  return Design::from_fsm(r->fsm);
}

// style.md habit 7: the same score and state hash with 1, 2 and 8 worker threads
TEST(Evaluation, ScoresAndStateHashesDoNotDependOnThreads) {
  const World world(testing::builtin("aac"));
  const Design d = f4();
  const std::vector<uint64_t> seeds = {1, 2, 3, 4, 5, 6, 7, 8};
  auto one = evaluate_seeds(world, d, seeds, 1);
  for (int jobs : {2, 8}) {
    auto many = evaluate_seeds(world, d, seeds, jobs);
    for (size_t k = 0; k < seeds.size(); ++k) {
      ASSERT_TRUE(one[k].ok() && many[k].ok());
      EXPECT_EQ(one[k]->score, many[k]->score) << "seed " << seeds[k] << " jobs " << jobs;
      EXPECT_EQ(one[k]->state_hash, many[k]->state_hash) << "seed " << seeds[k] << " jobs " << jobs;
    }
  }
}

// issue 14 item 6: one determinism test across worker counts on every built-in task, against
// state hashes recorded with engine 0.3.1 (the design model of 0.3.0: no run changed). The MPI
// ranks give the same runs too: DesignMpi.* and `./studio test` compare a design on 3 ranks with
// the threaded one byte for byte.
TEST(Evaluation, EveryBuiltInTaskGivesItsGoldenStateHashesOnAnyNumberOfThreads) {
  struct Golden {
    const char* task;
    uint64_t seed_1, seed_2;
  };
  // sca and aac seed 1 are also PseudoReality.DefaultPerturbationLeavesRunsBitIdentical's F4 goldens
  const Golden golden[] = {
      {"sca", 0xf4f245a5a01309f9ULL, 0xe901aa6145c32a06ULL},         {"lcn", 0x3e9eecae81818effULL, 0x4849df343ddd5d30ULL},
      {"cfa", 0x6dcffd30d7ccd9cbULL, 0xd24deb0caa4d1dd5ULL},         {"spc", 0xcbbbb41ee73b701eULL, 0x32dac0d33c008bb3ULL},
      {"aac", 0x841e00dcff067c17ULL, 0xfac7ce427b30646cULL},         {"aggregation", 0x537affa537f47de9ULL, 0x7b6d055785e8f7d3ULL},
      {"foraging", 0xd2bfd54df9cdab3bULL, 0x29f634b919310ffbULL},    {"smoke", 0x4cba25702ee3d6deULL, 0x9a5603db8e384bb4ULL},
  };
  const Design d = f4();
  for (const Golden& g : golden) {
    const World world(testing::builtin(g.task));
    for (int jobs : {1, 2, 8}) {
      auto runs = evaluate_seeds(world, d, {1, 2}, jobs);
      ASSERT_TRUE(runs[0].ok() && runs[1].ok()) << g.task;
      EXPECT_EQ(runs[0]->state_hash, g.seed_1) << g.task << " seed 1, " << jobs << " threads: 0x" << std::hex << runs[0]->state_hash;
      EXPECT_EQ(runs[1]->state_hash, g.seed_2) << g.task << " seed 2, " << jobs << " threads: 0x" << std::hex << runs[1]->state_hash;
    }
  }
}

TEST(Evaluation, DifferentSeedsGiveDifferentRuns) {
  const World world(testing::builtin("aac"));
  const Design d = f4();
  auto a = evaluate_run(world, d, 1), b = evaluate_run(world, d, 2);
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_NE(a->state_hash, b->state_hash);
}

TEST(Evaluation, RunLastsTheTaskDurationAndKeepsContactsWithinTheBound) {
  const World world(testing::builtin("sca"));
  auto r = read_fsm("--nstates 1 --s0 4 --att0 5");
  ASSERT_TRUE(r.ok());
  const Design attraction = Design::from_fsm(r->fsm);
  for (uint64_t seed = 1; seed <= 5; ++seed) {
    auto e = evaluate_run(world, attraction, seed);
    ASSERT_TRUE(e.ok());
    EXPECT_EQ(e->ticks, 1200);
    EXPECT_LE(e->penetration.max_robot_robot, kRobotRobotBound) << "seed " << seed;
    EXPECT_LE(e->penetration.max_robot_static, kRobotStaticBound) << "seed " << seed;
  }
}

TEST(Evaluation, NetworkDesignsRun) {
  const World world(testing::builtin("aac"));
  EvoWeights w{};
  w[24] = 2.0;  // bias to the left wheel only: the robots circle
  w[25 + 24] = 1.0;
  auto e = evaluate_run(world, Design::from_weights(w), 3);
  ASSERT_TRUE(e.ok());
  EXPECT_EQ(e->ticks, 1200);
  EXPECT_GE(e->score, 0);
}

}  // namespace
}  // namespace automode
