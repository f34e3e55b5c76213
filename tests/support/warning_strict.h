#pragma once
/// The warning-strict test floor (issue 14, item 6): a fixture through which a test hands every
/// warning a reader or validator gave. A warning the test did not announce with expect_warning()
/// fails it, and so does an announced one that never came: a reader that starts warning about
/// good input, or stops warning about bad input, is caught by the test that fed it.
#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace automode::testing {

class WarningStrictTest : public ::testing::Test {
 protected:
  /// A warning containing `substring` is expected (once or more) from the inputs that follow;
  /// it is matched against "<source>: <warning>".
  void expect_warning(const std::string& substring) { expected_.push_back({substring, false}); }

  /// The warnings one reader gave for `source`.
  void collect(const std::string& source, const std::vector<std::string>& warnings) {
    for (const std::string& w : warnings) take(source, w);
  }

  /// The warnings among a validator's issues (anything with `bool error` and `std::string
  /// message`); an error among them fails the test too.
  template <typename Issue>
  void collect_issues(const std::string& source, const std::vector<Issue>& issues) {
    for (const Issue& i : issues) {
      if (i.error) ADD_FAILURE() << source << ": unexpected error: " << i.message;
      else take(source, i.message);
    }
  }

  void TearDown() override {
    for (const std::string& w : unexpected_) ADD_FAILURE() << "unexpected warning: " << w;
    for (const Announced& e : expected_)
      if (!e.seen) ADD_FAILURE() << "expected a warning containing \"" << e.substring << "\", none came";
  }

 private:
  struct Announced {
    std::string substring;
    bool seen;
  };
  void take(const std::string& source, const std::string& warning) {
    const std::string named = source + ": " + warning;
    for (Announced& e : expected_)
      if (named.find(e.substring) != std::string::npos) {
        e.seen = true;
        return;
      }
    unexpected_.push_back(named);
  }
  std::vector<Announced> expected_;
  std::vector<std::string> unexpected_;
};

}  // namespace automode::testing
