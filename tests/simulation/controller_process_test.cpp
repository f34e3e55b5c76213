// U-Human controllers (robot-model.md §10, issue 6): a library runs in its own process, sees the
// RM1 variables as specified, draws from the robot's CONTROL stream, and whatever goes wrong in it
// ends only that run, with a message naming the seed.
#include "simulation/controller_process.h"

#include <gtest/gtest.h>

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <numbers>
#include <thread>

#include "simulation/evaluation.h"
#include "simulation/pseudo_reality.h"
#include "tasks/task_catalog.h"

namespace automode {
namespace {

std::string lib(const std::string& name) { return std::string(AUTOMODE_LIB_DIR) + "/lib" + name + ".so"; }

Design external(const std::string& name, double step_timeout_s = 2.0) {
  ExternalController c;
  c.library = lib(name);
  c.step_timeout_s = step_timeout_s;
  return Design::from_external(c);
}

const World& aac() {
  static const World w(*find_task("aac"));
  return w;
}

// The same rule as tests/controllers/every_input.cpp, written against the in-process RM1.2 layer
// with the mappings of robot-model.md §10: ground 0 → black, 1 → white, else gray; range_cm / 100;
// bearing in [0, 2π).
WheelCommand every_input_rule(int robot, const ReferenceModel12& rm, RandomStream& control) {
  const auto& p = rm.raw_proximity();
  const auto& li = rm.raw_light();
  const double front = p[0] + p[7], left = li[1] + li[2];
  double nb = 0;
  for (const RabPacket& k : rm.current_packets()) {
    const double b = k.bearing < 0 ? k.bearing + 2 * std::numbers::pi : k.bearing;
    nb += k.range_cm / 100.0 * std::cos(b);
  }
  const int ground = rm.ground() == 0.0 ? 0 : rm.ground() == 1.0 ? 2 : 1;
  const double g = 2.0 * ground;
  const double noise = control.uniform(-0.01, 0.01) + 0.001 * control.normal();
  const double l = 0.08 - 0.05 * front + 0.01 * left + 0.002 * nb + 0.01 * g + noise;
  const double r = 0.08 + 0.05 * front - 0.01 * left + 0.001 * static_cast<double>(rm.current_packets().size()) -
                   0.005 * g + 0.0001 * (robot + 1);
  return {std::clamp(l, -0.16, 0.16), std::clamp(r, -0.16, 0.16)};
}

TEST(ControllerProcess, TheSkeletonsStillRobotRunsLikeAnInProcessStillController) {
  auto out = evaluate_run(aac(), external("controller_still"), 7);
  auto in = evaluate_run(aac(), Design::from_function([](int, const ReferenceModel12&, RandomStream&) {
                           return WheelCommand{};
                         }),
                         7);
  ASSERT_TRUE(out.ok()) << out.error().message;
  ASSERT_TRUE(in.ok());
  EXPECT_EQ(out->state_hash, in->state_hash);
  EXPECT_EQ(out->score, in->score);
  EXPECT_EQ(out->ticks, aac().task.ticks());
}

TEST(ControllerProcess, EveryRm1VariableAndTheControlStreamReachTheLibraryAsSpecified) {
  for (uint64_t seed : {3, 11}) {
    auto out = evaluate_run(aac(), external("controller_every_input"), seed);
    auto in = evaluate_run(aac(), Design::from_function(every_input_rule), seed);
    ASSERT_TRUE(out.ok()) << out.error().message;
    ASSERT_TRUE(in.ok());
    EXPECT_EQ(out->state_hash, in->state_hash) << "seed " << seed;
    EXPECT_EQ(out->score, in->score);
  }
}

TEST(ControllerProcess, ThePseudoRealityPreRunHandsTheControlStreamOnAsInProcess) {
  auto profile = load_pseudo_reality_profile("default");
  ASSERT_TRUE(profile.ok()) << profile.error().message;
  auto options = pseudo_reality_options(*profile, aac().task);
  ASSERT_TRUE(options.ok()) << options.error().message;
  auto out = evaluate_run(aac(), external("controller_every_input"), 5, *options);
  auto in = evaluate_run(aac(), Design::from_function(every_input_rule), 5, *options);
  ASSERT_TRUE(out.ok()) << out.error().message;
  ASSERT_TRUE(in.ok());
  EXPECT_EQ(out->state_hash, in->state_hash);
}

TEST(ControllerProcess, RunsOnManyThreadsGiveTheSameResultsAsOne) {
  const std::vector<uint64_t> seeds{1, 2, 3, 4};
  auto one = evaluate_seeds(aac(), external("controller_every_input"), seeds, 1);
  auto two = evaluate_seeds(aac(), external("controller_every_input"), seeds, 2);
  for (size_t k = 0; k < seeds.size(); ++k) {
    ASSERT_TRUE(one[k].ok() && two[k].ok());
    EXPECT_EQ(one[k]->state_hash, two[k]->state_hash);
  }
}

void expect_failure(const Expected<EvaluationResult>& r, const std::string& part) {
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("seed 42: "), std::string::npos) << r.error().message;
  EXPECT_NE(r.error().message.find(part), std::string::npos) << r.error().message;
}

TEST(ControllerProcess, ACrashStopsTheRunAndNamesTheSeed) {
  auto r = evaluate_run(aac(), external("controller_crash"), 42);
  ASSERT_FALSE(r.ok());
  const std::string& m = r.error().message;
  EXPECT_NE(m.find("seed 42: "), std::string::npos) << m;
  // a signal, or the sanitizer's exit code when the host is built with ASan
  EXPECT_TRUE(m.find("crashed with signal 11") != std::string::npos || m.find("exited with status") != std::string::npos)
      << m;
  EXPECT_NE(m.find("tick 5"), std::string::npos) << m;
  // the caller is unharmed and the next run works
  EXPECT_TRUE(evaluate_run(aac(), external("controller_still"), 42).ok());
}

TEST(ControllerProcess, AHangPastTheLimitIsStopped) {
  expect_failure(evaluate_run(aac(), external("controller_hang", 0.3), 42), "took longer than 0.3 s");
}

// issue 14 F10: garbage on the wire waited for the 15 s timeout and was called "an endless loop?"
TEST(ControllerProcess, GarbageOnTheWireIsSaidAtOnce) {
  expect_failure(evaluate_run(aac(), external("controller_garbles_wire", 15), 42),
                 "the controller host's answer is not the wire protocol (code 0xefbeadde, 2147483647 bytes): does the "
                 "library write to file descriptor 3?");
  EXPECT_TRUE(evaluate_run(aac(), external("controller_still"), 42).ok());
}

// a process that is gone, or a zombie waiting for its reaper
bool gone(pid_t pid) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string pid_text, name, state;
  if (!(stat >> pid_text >> name >> state)) return true;
  return state == "Z" || state == "X";
}

// issue 14 F8: a process a controller forked outlived its evaluation
TEST(ControllerProcess, WhatAControllerForksEndsWithTheEvaluation) {
  const std::string file = ::testing::TempDir() + "controller_forked_pid";
  std::remove(file.c_str());
  ::setenv("AUTOMODE_TEST_FORKED_PID_FILE", file.c_str(), 1);
  auto r = evaluate_run(aac(), external("controller_forks"), 42);
  ::unsetenv("AUTOMODE_TEST_FORKED_PID_FILE");
  ASSERT_TRUE(r.ok()) << r.error().message;
  pid_t child = 0;
  ASSERT_TRUE(static_cast<bool>(std::ifstream(file) >> child)) << "the controller did not fork";
  ASSERT_GT(child, 0);
  // the kill is sent before evaluate_run returns; the kernel may take a moment to deliver it
  bool ended = gone(child);
  for (int k = 0; k < 200 && !ended; ++k) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    ended = gone(child);
  }
  if (!ended) ::kill(child, SIGKILL);  // leave no process behind even when the test fails
  EXPECT_TRUE(ended) << "pid " << child << " outlived the evaluation";
}

TEST(ControllerProcess, NanAndOutOfRangeSpeedsStopTheRun) {
  expect_failure(evaluate_run(aac(), external("controller_nan"), 42), "robot 1 returned left wheel speed nan m/s at tick 5");
  expect_failure(evaluate_run(aac(), external("controller_too_fast"), 42), "right wheel speed 0.2 m/s at tick 5");
}

TEST(ControllerProcess, AnExceptionIsReportedWithItsMessage) {
  expect_failure(evaluate_run(aac(), external("controller_throws"), 42), "robot 1: step() at tick 5 threw: boom");
}

TEST(ControllerProcess, TheLoaderRefusesALibraryWithoutTheEntryPointOrWithAnotherAbi) {
  ExternalController c;
  c.library = lib("controller_no_entry");
  auto none = check_controller_library(c);
  ASSERT_FALSE(none.ok());
  EXPECT_NE(none.error().message.find("no symbol automode_controller_entry"), std::string::npos) << none.error().message;
  c.library = lib("controller_wrong_abi");
  auto other = check_controller_library(c);
  ASSERT_FALSE(other.ok());
  // its create() traps: had the loader called it before checking the version, the message would be a crash
  EXPECT_NE(other.error().message.find("ABI version 99, expected 1"), std::string::npos) << other.error().message;
  c.library = lib("controller_still");
  auto still = check_controller_library(c);
  ASSERT_TRUE(still.ok()) << still.error().message;
  EXPECT_EQ(*still, "Still");
  c.library = "/nonexistent/libx.so";
  auto missing = check_controller_library(c);
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().message.find("/nonexistent/libx.so: no such file"), std::string::npos);
}

}  // namespace
}  // namespace automode
