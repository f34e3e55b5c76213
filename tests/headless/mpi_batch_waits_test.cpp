// The accounting of an MPI design's slot time: every slot-second of an iteration is busy,
// hand-over, a wait at the synchronisation point or a wait for the optimiser.
#include "headless/mpi_batch_waits.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>

namespace automode::cli {
namespace {

BatchRecord batch(int iteration, const std::string& phase, long runs, double start, double end, double busy,
                  double handover, double cpu = 0) {
  BatchRecord b;
  b.iteration = iteration;
  b.phase = phase;
  b.runs = runs;
  b.start_s = start;
  b.end_s = end;
  b.busy_s = busy;
  b.handover_s = handover;
  b.dispatcher_cpu_s = cpu;
  return b;
}

size_t columns(const std::string& line) { return static_cast<size_t>(std::count(line.begin(), line.end(), ',')) + 1; }

TEST(MpiBatchWaits, SlotTimeSplitsIntoBusyHandoverSyncAndOptimiser) {
  BatchWaits w(2, 2, 1);
  // 1 s of start-up, then 2 s with 3 s busy and 0.2 s hand-over: 0.8 slot-s wait at the end
  EXPECT_FALSE(w.add(batch(1, "race", 4, 1.0, 3.0, 3.0, 0.2, 0.01)));
  // 0.5 s of optimiser, then a batch where both slots stay busy
  EXPECT_FALSE(w.add(batch(1, "race", 2, 3.5, 4.5, 2.0, 0.0, 0.01)));
  const auto closed = w.add(batch(2, "race", 3, 4.6, 5.6, 1.5, 0.1));
  ASSERT_TRUE(closed);
  EXPECT_EQ(closed->iteration, 1);
  EXPECT_EQ(closed->batches, 2);
  EXPECT_EQ(closed->runs, 6);
  EXPECT_EQ(closed->batch_min, 2);
  EXPECT_EQ(closed->batch_max, 4);
  EXPECT_DOUBLE_EQ(closed->wall_s, 4.5);
  EXPECT_DOUBLE_EQ(closed->busy_s, 5.0);
  EXPECT_DOUBLE_EQ(closed->handover_s, 0.2);
  EXPECT_NEAR(closed->sync_wait_s, 0.8, 1e-12);
  EXPECT_DOUBLE_EQ(closed->optimiser_wait_s, 3.0);
  EXPECT_DOUBLE_EQ(closed->dispatcher_cpu_s, 0.02);
  EXPECT_NEAR(closed->busy_s + closed->handover_s + closed->sync_wait_s + closed->optimiser_wait_s, 2 * closed->wall_s, 1e-12);
  EXPECT_NEAR(closed->efficiency(2), 5.0 / 9.0, 1e-12);

  const auto last = w.finish();
  ASSERT_TRUE(last);
  EXPECT_EQ(last->iteration, 2);
  EXPECT_NEAR(last->optimiser_wait_s, 2 * 0.1, 1e-12);
  EXPECT_FALSE(w.finish());
  const auto t = w.totals();
  EXPECT_EQ(t.batches, 3);
  EXPECT_EQ(t.runs, 9);
  EXPECT_NEAR(t.wall_s, 5.6, 1e-12);
}

TEST(MpiBatchWaits, APhaseChangeClosesTheIterationAndTheHandoverEstimateIsCapped) {
  BatchWaits w(3, 3, 2);
  w.add(batch(4, "race", 9, 0, 1, 2.9, 0.5));  // hand-over over-estimated: capped at what the runs leave
  const auto closed = w.add(batch(4, "post-selection", 3, 1, 2, 3, 0));
  ASSERT_TRUE(closed);
  EXPECT_EQ(closed->phase, "race");
  EXPECT_EQ(closed->session, 2);
  EXPECT_NEAR(closed->handover_s, 0.1, 1e-12);
  EXPECT_EQ(closed->sync_wait_s, 0);
  EXPECT_NEAR(closed->busy_s + closed->handover_s + closed->sync_wait_s + closed->optimiser_wait_s, 3 * closed->wall_s, 1e-12);
}

TEST(MpiBatchWaits, CsvRowsMatchTheirHeadersOneRowPerIterationAndBatch) {
  BatchWaits w(2, 2, 1);
  w.add(batch(1, "race", 4, 0, 1, 2, 0));
  w.add(batch(1, "race", 2, 1, 2, 2, 0));
  w.add(batch(2, "race", 2, 2, 3, 2, 0));
  w.finish();
  std::istringstream waits(w.waits_rows()), batches(w.batches_rows());
  int rows = 0;
  for (std::string line; std::getline(waits, line); ++rows) {
    EXPECT_EQ(columns(line), columns(BatchWaits::waits_header())) << line;
    EXPECT_EQ(line.rfind("1,", 0), 0u) << "the session comes first";
  }
  EXPECT_EQ(rows, 2);
  rows = 0;
  for (std::string line; std::getline(batches, line); ++rows) EXPECT_EQ(columns(line), columns(BatchWaits::batches_header()));
  EXPECT_EQ(rows, 3);
  EXPECT_NE(w.summary(w.iterations().front(), "iteration").find("iteration 1 race: 2 batches of 2-4 runs"), std::string::npos);
}

TEST(MpiBatchWaits, NextSessionFollowsTheFileOrRefusesAForeignOne) {
  const std::string header = BatchWaits::waits_header();
  EXPECT_EQ(next_session("", header), 1);
  EXPECT_EQ(next_session(header + "\n", header), 1);
  EXPECT_EQ(next_session(header + "\n1,1,race\n2,3,race\n2,4,race\n", header), 3);
  EXPECT_EQ(next_session("run,design_id\n1,x\n", header), std::nullopt);
}

}  // namespace
}  // namespace automode::cli
