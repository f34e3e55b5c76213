// Friedman with replicates (Mack–Skillings) against R. ms() is the R function of
// tests/experiments/analysis/study_analysis_test.cpp (the statistic written from its definition).
#include "core/statistics/friedman_replicates.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace automode {
namespace {

TEST(FriedmanReplicates, NoTiesMatchesTheTextbookFormula) {
  // two blocks, c = 3 replicates, k = 3
  const std::vector<ReplicateBlock> blocks = {{{3.1, 2.0, 5.2}, {4.4, 1.5, 6.3}, {2.2, 0.7, 4.1}},
                                              {{9, 8, 7.5}, {6, 5.5, 10}, {1, 2, 3}}};
  const ReplicateFriedman f = friedman_replicates(blocks);
  ASSERT_TRUE(f.test.defined);
  // Rscript -e 'x <- c(3.1,2.0,5.2, 4.4,1.5,6.3, 2.2,0.7,4.1, 9,8,7.5, 6,5.5,10, 1,2,3);
  //   task <- rep(c("a","b"), each=9); method <- rep(c("A","B","C"), 6); n<-2; k<-3; c<-3; N<-n*k*c; S<-0;
  //   for (t in c("a","b")) { i<-task==t; S<-S+tapply(rank(x[i]), method[i], mean) };
  //   print(12/(k*(N+n))*sum(S^2)-3*(N+n), digits=17)'   (Hollander & Wolfe's Mack–Skillings) → 5.3777777777777782
  EXPECT_NEAR(f.test.statistic, 5.3777777777777782, 1e-12);
  // Rscript -e 'pchisq(5.3777777777777782, 2, lower.tail=FALSE)' → 0.067956404555067976
  EXPECT_NEAR(f.test.p_value, 0.067956404555067976, 1e-13);
  // mean scaled ranks summed over blocks: ms(x, task, method)$R → 4, 2.7777777777777777, 5.2222222222222223
  EXPECT_NEAR(f.test.rank_sums[0], 4.0, 1e-12);
  EXPECT_NEAR(f.test.rank_sums[1], 2.7777777777777777, 1e-12);
  EXPECT_NEAR(f.test.rank_sums[2], 5.2222222222222223, 1e-12);
  // ms(x, task, method)$A → 25.97530864197531
  EXPECT_NEAR(f.test.sum_sq_ranks, 25.97530864197531, 1e-12);
  // ms(...)$CD → 4.2222222222222339 (Conover on the per-block means, b = 2)
  EXPECT_NEAR(conover_keep(f.test, 2).critical_difference, 4.2222222222222339, 1e-9);
  // block a, replicate 2 (4.4, 1.5, 6.3): pooled ranks 7, 2, 9 → (r + 1)/3
  EXPECT_DOUBLE_EQ(f.scaled_ranks[0][1][0], 8.0 / 3);
  EXPECT_DOUBLE_EQ(f.scaled_ranks[0][1][1], 1.0);
  EXPECT_DOUBLE_EQ(f.scaled_ranks[0][1][2], 10.0 / 3);
}

TEST(FriedmanReplicates, OneReplicateIsFriedmanWithTiesAndInfinity) {
  // c = 1 in every block: rank within the block as Friedman does
  const std::vector<ReplicateBlock> blocks = {{{1, 2, 3}}, {{2, 2, 1}}, {{5, INFINITY, INFINITY}}, {{0, 1, 0}}};
  const ReplicateFriedman f = friedman_replicates(blocks);
  ASSERT_TRUE(f.test.defined);
  // Rscript -e 'y <- matrix(c(1,2,3, 2,2,1, 5,Inf,Inf, 0,1,0), ncol=3, byrow=TRUE); friedman.test(y)'
  //   → Friedman chi-squared = 2.4615384615384617, p-value = 0.29206782369141415
  EXPECT_NEAR(f.test.statistic, 2.4615384615384617, 1e-12);
  EXPECT_NEAR(f.test.p_value, 0.29206782369141415, 1e-13);
  const FriedmanResult paired = friedman_test({{1, 2, 3}, {2, 2, 1}, {5, INFINITY, INFINITY}, {0, 1, 0}});
  EXPECT_EQ(f.test.rank_sums, paired.rank_sums);
  EXPECT_EQ(f.test.sum_sq_ranks, paired.sum_sq_ranks);
}

TEST(FriedmanReplicates, AllTiedIsUndefined) {
  const ReplicateFriedman f = friedman_replicates({{{1, 1}, {1, 1}}, {{2, 2}}});
  EXPECT_FALSE(f.test.defined);
  EXPECT_TRUE(std::isnan(f.test.statistic));
  EXPECT_EQ(f.test.p_value, 1.0);
  EXPECT_TRUE(friedman_replicates({}).test.rank_sums.empty());
}

}  // namespace
}  // namespace automode
