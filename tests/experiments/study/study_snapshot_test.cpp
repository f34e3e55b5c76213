// DIR/study.json: round trip, and what counts as a different study.
#include "experiments/study/study_snapshot.h"

#include <gtest/gtest.h>

#include "study_fixtures.h"

namespace automode {
namespace {

StudySnapshot sample() {
  StudySnapshot s;
  s.source = "resources/studies/study-b.json";
  s.base_dir = "/work/resources/studies";
  s.study_text = testing::table2_study().dump();
  s.task_texts = {{"sca", "{\"id\":\"sca\",\"x\":1}"}, {"lcn", "{\"id\":\"lcn\"}"}};
  s.fixed_designs = {{"C-Human", "sca", "c-human", "designs/sca.fsm", design_hash("a"), "a"}};
  s.pseudo_reality_profile = "{\"wheel_noise\":0.1}";
  s.version = "0.5.0";
  return s;
}

TEST(StudySnapshot, RoundTripIsTheSameStudy) {
  const StudySnapshot a = sample();
  auto b = parse_snapshot(snapshot_json(a), "study.json");
  ASSERT_TRUE(b) << b.error().message;
  EXPECT_EQ(b->base_dir, a.base_dir);
  EXPECT_EQ(b->fixed_designs.size(), 1u);
  EXPECT_EQ(snapshot_difference(a, *b), "");
  // where the study file lived and which version ran it do not make it another study
  StudySnapshot moved = *b;
  moved.source = "elsewhere.json";
  moved.version = "0.6.0";
  EXPECT_EQ(snapshot_difference(a, moved), "");
}

TEST(StudySnapshot, DifferencesAreNamed) {
  const StudySnapshot a = sample();
  StudySnapshot b = a;
  auto j = testing::table2_study();
  j["seed"] = 7;
  b.study_text = j.dump();
  EXPECT_EQ(snapshot_difference(a, b), "the study file differs at seed (2015 then, 7 now)");
  b = a;
  b.task_texts["sca"] = "{\"id\":\"sca\",\"x\":2}";
  EXPECT_EQ(snapshot_difference(a, b), "the task sca differs at x (1 then, 2 now)");
  b = a;
  b.fixed_designs[0].design_hash = design_hash("b");
  EXPECT_EQ(snapshot_difference(a, b).rfind("the design of C-Human on sca differs", 0), 0u);
  b = a;
  b.pseudo_reality_profile = "{\"wheel_noise\":0.2}";
  EXPECT_EQ(snapshot_difference(a, b), "the pseudo-reality profile differs at wheel_noise (0.1 then, 0.2 now)");
}

TEST(StudySnapshot, NotASnapshot) {
  auto s = parse_snapshot("{\"format\":\"x\"}", "DIR/study.json");
  ASSERT_FALSE(s);
  EXPECT_EQ(s.error().message.rfind("DIR/study.json: not a study run", 0), 0u);
}

}  // namespace
}  // namespace automode
