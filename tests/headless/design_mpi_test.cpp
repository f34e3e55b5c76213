// `automode design --mpi` under mpirun on the smoke task: the same design as threads, rank 0
// simulating and not spinning, the per-iteration waits in readable files, and a job killed as a
// scheduler kills it (SIGTERM to mpirun) resumed under mpirun to the uninterrupted result.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "cli_runner.h"

namespace automode {
namespace {

using testing::run_cli;
using testing::slurp;

std::string dir(const std::string& name) {
  const std::string d = ::testing::TempDir() + "design_mpi_" + name;
  std::filesystem::remove_all(d);
  return d;
}

// Release stage only: Open MPI's allocations left at MPI_Finalize would be LeakSanitizer reports
// (./studio test sets ASAN_OPTIONS for its sanitizer stage), and its end-to-end designs repeat
// simulations the sanitizer stage already runs
bool have_mpirun() {
  return std::getenv("ASAN_OPTIONS") == nullptr && std::system("command -v mpirun >/dev/null 2>&1") == 0;
}

std::string mpirun(int ranks) {
  return "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 mpirun --oversubscribe -np " + std::to_string(ranks) +
         " " + std::string(AUTOMODE_BIN_DIR) + "/automode ";
}

int run_mpi(int ranks, const std::string& args, std::string* out = nullptr) {
  const std::string log = ::testing::TempDir() + "design_mpi_out.txt";
  const int status = std::system((mpirun(ranks) + args + " >" + log + " 2>&1").c_str());
  if (out) *out = slurp(log);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// a CSV file as rows of named fields
std::vector<std::map<std::string, std::string>> read_csv(const std::string& path) {
  std::istringstream in(slurp(path));
  std::string line;
  std::vector<std::string> names;
  std::getline(in, line);
  for (std::stringstream h(line); std::getline(h, line, ',');) names.push_back(line);
  std::vector<std::map<std::string, std::string>> rows;
  while (std::getline(in, line)) {
    std::map<std::string, std::string> row;
    std::stringstream f(line);
    for (const auto& n : names) std::getline(f, row[n], ',');
    rows.push_back(row);
  }
  return rows;
}

double number(const std::map<std::string, std::string>& row, const std::string& name) { return std::stod(row.at(name)); }

TEST(DesignMpi, SameDesignAsThreadsWithTheWaitsOfEveryIteration) {
  if (!have_mpirun()) GTEST_SKIP() << "no mpirun, or a sanitizer build";
  const std::string threads = dir("threads"), ranks = dir("ranks");
  auto t = run_cli("design --method chocolate --task smoke --budget 1500 --seed 3 --jobs 2 --quiet --out " + threads);
  ASSERT_EQ(t.exit_code, 0) << t.err;
  std::string out;
  ASSERT_EQ(run_mpi(3, "design --method chocolate --task smoke --budget 1500 --seed 3 --mpi --out " + ranks, &out), 0) << out;
  EXPECT_EQ(slurp(threads + "/design.json"), slurp(ranks + "/design.json"));
  EXPECT_EQ(slurp(threads + "/log.jsonl"), slurp(ranks + "/log.jsonl"));
  EXPECT_NE(out.find("waiting at the race's synchronisation points"), std::string::npos) << out;

  const auto design = nlohmann::json::parse(slurp(ranks + "/design.json"));
  const auto waits = read_csv(ranks + "/mpi_waits.csv");
  ASSERT_FALSE(waits.empty());
  long runs = 0;
  double wall = 0, cpu = 0;
  for (const auto& w : waits) {
    EXPECT_EQ(w.at("session"), "1");
    EXPECT_EQ(w.at("ranks"), "3");
    EXPECT_EQ(w.at("slots"), "3");
    runs += std::stol(w.at("runs"));
    // every slot-second is accounted for once
    const double parts = number(w, "busy_s") + number(w, "handover_s") + number(w, "sync_wait_s") + number(w, "optimiser_wait_s");
    EXPECT_NEAR(parts, 3 * number(w, "wall_s"), 1e-3 + 1e-3 * parts) << w.at("iteration");
    EXPECT_GT(number(w, "busy_s"), 0);
    wall += number(w, "wall_s");
    cpu += number(w, "dispatcher_cpu_s");
  }
  EXPECT_EQ(runs, design["simulations_used"].get<long>());
  // a dispatcher polling on a core would take about all of the wall time
  EXPECT_LT(cpu, 0.25 * wall) << "rank 0's dispatcher CPU " << cpu << " s of " << wall << " s";
  // one row per iteration, and the batches add up to them
  std::map<int, long> by_iteration;
  for (const auto& b : read_csv(ranks + "/mpi_batches.csv")) by_iteration[std::stoi(b.at("iteration"))] += std::stol(b.at("runs"));
  for (const auto& w : waits) EXPECT_EQ(by_iteration[std::stoi(w.at("iteration"))], std::stol(w.at("runs")));
  const auto messages = read_csv(ranks + "/mpi_messages.csv");
  ASSERT_EQ(messages.size(), 2u);  // ranks 1 and 2
  EXPECT_GT(number(messages[0], "rtt_median_us"), 0);
  EXPECT_GT(number(messages[0], "request_bytes"), 8);
}

TEST(DesignMpi, OneRankSimulatesAlone) {
  if (!have_mpirun()) GTEST_SKIP() << "no mpirun, or a sanitizer build";
  const std::string threads = dir("one_threads"), one = dir("one");
  ASSERT_EQ(run_cli("design --method vanilla --task smoke --budget 300 --seed 5 --jobs 1 --quiet --out " + threads).exit_code, 0);
  std::string out;
  ASSERT_EQ(run_mpi(1, "design --method vanilla --task smoke --budget 300 --seed 5 --quiet --mpi --out " + one, &out), 0) << out;
  EXPECT_EQ(slurp(threads + "/design.json"), slurp(one + "/design.json"));
  EXPECT_TRUE(read_csv(one + "/mpi_messages.csv").empty());
}

TEST(DesignMpi, KilledByTheSchedulerThenResumedUnderMpirun) {
  if (!have_mpirun()) GTEST_SKIP() << "no mpirun, or a sanitizer build";
  const std::string whole = dir("whole"), killed = dir("killed");
  const std::string args = "design --method chocolate --task smoke --budget 3000 --seed 9 --quiet --mpi --out ";
  ASSERT_EQ(run_cli("design --method chocolate --task smoke --budget 3000 --seed 9 --quiet --out " + whole).exit_code, 0);
  // SIGTERM to mpirun, as Slurm does at the time limit or on scancel; mpirun passes it to the ranks
  ASSERT_EQ(std::system((mpirun(3) + args + killed + " >/dev/null 2>&1 & echo $! > " + killed + ".pid").c_str()), 0);
  for (int i = 0; i < 1000; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    const std::string l = slurp(killed + "/evaluations.csv");
    if (std::count(l.begin(), l.end(), '\n') > 1200) break;
  }
  ASSERT_EQ(std::system(("p=$(cat " + killed + ".pid); kill -TERM $p; while kill -0 $p 2>/dev/null; do sleep 0.05; done").c_str()), 0);
  ASSERT_FALSE(std::filesystem::exists(killed + "/design.json")) << "killed too late: raise the budget";
  int sessions_before = 0;
  for (const auto& b : read_csv(killed + "/mpi_batches.csv")) sessions_before = std::max(sessions_before, std::stoi(b.at("session")));

  std::string out;
  ASSERT_EQ(run_mpi(2, "design --resume " + killed + " --mpi --quiet", &out), 0) << out;
  EXPECT_EQ(slurp(whole + "/design.json"), slurp(killed + "/design.json"));
  EXPECT_EQ(slurp(whole + "/log.jsonl"), slurp(killed + "/log.jsonl"));
  int sessions_after = 0;
  for (const auto& b : read_csv(killed + "/mpi_batches.csv")) sessions_after = std::max(sessions_after, std::stoi(b.at("session")));
  EXPECT_EQ(sessions_after, sessions_before + 1);
}

}  // namespace
}  // namespace automode
