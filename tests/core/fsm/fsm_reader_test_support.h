#pragma once
// The strings of modules-and-fsm.md §6 and small helpers shared by the FSM reader tests.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/fsm/fsm_reader.h"

namespace automode::fsm_testing {

// strings of modules-and-fsm.md §6
inline constexpr const char* kFig2Named =
    "--nstates 2 --s0 attraction --alpha0 5 --n0 1 --n0x0 1 --c0x0 black-floor --beta0x0 1 --s1 stop --n1 2 --n1x0 0 "
    "--c1x0 fixed-probability --beta1x0 0.25 --n1x1 0 --c1x1 gray-floor --beta1x1 1";
inline constexpr const char* kFig2 =
    "--nstates 2 --s0 4 --att0 5 --n0 1 --n0x0 0 --c0x0 0 --p0x0 1 --s1 1 --n1 2 --n1x0 0 --c1x0 5 --p1x0 0.25 "
    "--n1x1 0 --c1x1 1 --p1x1 1";
inline constexpr const char* kThreeStates =
    "--nstates 3 --s0 0 --rwm0 50 --n0 2 --n0x0 0 --c0x0 0 --p0x0 0.8 --n0x1 1 --c0x1 3 --p0x1 4 --w0x1 10.5 --s1 1 "
    "--n1 1 --n1x0 1 --c1x0 5 --p1x0 0.1 --s2 2";
inline constexpr const char* kOneState = "--nstates 1 --s0 0 --rwm0 20";
inline constexpr const char* kFourStates =
    "--nstates 4 --s0 5 --rep0 2.7 --n0 1 --n0x0 2 --c0x0 2 --p0x0 0.35 --s1 3 --n1 2 --n1x0 0 --c1x0 4 --p1x0 3 "
    "--w1x0 5.25 --n1x1 2 --c1x1 5 --p1x1 0.05 --s2 0 --rwm2 7 --n2 1 --n2x0 2 --c2x0 0 --p2x0 1 --s3 1 --n3 1 "
    "--n3x0 1 --c3x0 3 --p3x0 2 --w3x0 20";
// §8's candidate example
inline constexpr const char* kIraceCandidate =
    "--nstates 2 --s0 4 --att0 3.52 --n0 1 --n0x0 0 --c0x0 3 --p0x0 4 --w0x0 10.5 --s1 1 --n1 1 --n1x0 0 --c1x0 0 "
    "--p1x0 0.37";

inline FsmReadResult read_ok(std::string_view text, const FsmReadOptions& options = {}) {
  auto result = read_fsm(text, options);
  EXPECT_TRUE(result.ok()) << (result.ok() ? "" : result.error().message) << "\n  in: " << text;
  return result.ok() ? *result : FsmReadResult{};
}

inline std::string read_error(std::string_view text, const FsmReadOptions& options = {}) {
  auto result = read_fsm(text, options);
  EXPECT_FALSE(result.ok()) << "accepted: " << text;
  return result.ok() ? std::string() : result.error().message;
}

inline ModuleParams params(std::vector<std::pair<std::string, double>> values) { return ModuleParams{std::move(values)}; }

}  // namespace automode::fsm_testing
