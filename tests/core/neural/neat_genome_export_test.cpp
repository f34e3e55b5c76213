// EvoStick → ARGoS3-NEAT genome (design-methods.md §8.4), checked against the layout of
// demiurge-project/ARGoS3-NEAT:startgen/evostickstartgenes and the reader src/NEAT/genome.cpp.
#include "core/neural/neat_genome_export.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <map>
#include <sstream>
#include <vector>

namespace automode {
namespace {

std::vector<std::vector<std::string>> lines_of(const std::string& text) {
  std::vector<std::vector<std::string>> out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream words(line);
    std::vector<std::string> w;
    for (std::string t; words >> t;) w.push_back(t);
    if (!w.empty()) out.push_back(w);
  }
  return out;
}

EvoWeights distinct_weights() {
  EvoWeights w{};
  for (int k = 0; k < kEvoWeights; ++k) w[k] = std::round((k - 24.5) / 5.0 * 1e6) / 1e6 + 1e-7 * k;  // all different
  return w;
}

TEST(NeatGenomeExport, LayoutOfTheStartGenome) {
  const auto lines = lines_of(neat_genome_text(EvoWeights{}, 7));
  size_t i = 0;
  ASSERT_EQ(lines[i][0], "/*");  // a comment LoadNetwork skips
  while (lines[i].back() != "*/") ++i;
  ++i;
  EXPECT_EQ(lines[i++], (std::vector<std::string>{"genomestart", "7"}));
  // the trait line of evostickstartgenes: trait id 1 and NEAT's 8 trait parameters
  EXPECT_EQ(lines[i++], (std::vector<std::string>{"trait", "1", "0.1", "0", "0", "0", "0", "0", "0", "0"}));
  for (int node = 1; node <= 24; ++node)  // sensors: type SENSOR (1), placement INPUT (1)
    EXPECT_EQ(lines[i++], (std::vector<std::string>{"node", std::to_string(node), "0", "1", "1"}));
  EXPECT_EQ(lines[i++], (std::vector<std::string>{"node", "25", "0", "1", "3"}));  // the bias: placement BIAS (3)
  EXPECT_EQ(lines[i++], (std::vector<std::string>{"node", "26", "0", "0", "2"}));  // outputs: NEURON (0), OUTPUT (2)
  EXPECT_EQ(lines[i++], (std::vector<std::string>{"node", "27", "0", "0", "2"}));
  for (int in = 1; in <= 25; ++in)
    for (int out = 26; out <= 27; ++out) {
      const int innovation = 2 * (in - 1) + (out - 26) + 1;  // 1..50 as in the start genome
      EXPECT_EQ(lines[i++], (std::vector<std::string>{"gene", "1", std::to_string(in), std::to_string(out), "0", "0",
                                                       std::to_string(innovation), "0", "1"}));
    }
  EXPECT_EQ(lines[i++], (std::vector<std::string>{"genomeend", "7"}));
  EXPECT_EQ(i, lines.size());
}

TEST(NeatGenomeExport, WeightOfInputIOutputOIsOnTheGeneFromNodeIPlus1ToNode26PlusO) {
  const EvoWeights w = distinct_weights();
  int genes = 0;
  for (const auto& line : lines_of(neat_genome_text(w))) {
    if (line[0] != "gene") continue;
    ++genes;
    ASSERT_EQ(line.size(), 9u);
    const int in = std::stoi(line[2]), out = std::stoi(line[3]);
    ASSERT_TRUE(in >= 1 && in <= 25 && (out == 26 || out == 27));
    const double expected = w[(out - 26) * kEvoInputs + (in - 1)];
    EXPECT_EQ(std::strtod(line[4].c_str(), nullptr), expected) << "gene " << in << " -> " << out;  // exact round trip
    EXPECT_EQ(line[5], "0");  // not recurrent
    EXPECT_EQ(line[8], "1");  // enabled
  }
  EXPECT_EQ(genes, kEvoWeights);
}

TEST(NeatGenomeExport, NetworkReadFromTheGenomeDrivesTheWheelsAsEvoStick) {
  // NEAT feeds sensor node k with input k − 1 (node 25, the bias, gets 1) and the outputs are
  // nodes 26 (left) and 27 (right) with sigmoid(4.924273·s): rebuild that from the text
  const EvoWeights w = distinct_weights();
  std::map<int, std::vector<std::pair<int, double>>> incoming;
  for (const auto& line : lines_of(neat_genome_text(w)))
    if (line[0] == "gene") incoming[std::stoi(line[3])].push_back({std::stoi(line[2]), std::strtod(line[4].c_str(), nullptr)});
  std::array<double, kEvoInputs> x{};
  for (int i = 0; i < kEvoInputs; ++i) x[i] = std::fmod(0.37 * (i + 1), 1.0);
  x[24] = 1;  // bias
  const WheelCommand expected = evostick_outputs(w, x);
  double v[2];
  for (int o = 0; o < 2; ++o) {
    double s = 0;
    for (auto [node, weight] : incoming[26 + o]) s += weight * x[node - 1];
    v[o] = 0.12 * (2 / (1 + std::exp(-4.924273 * s)) - 1);
  }
  EXPECT_DOUBLE_EQ(v[0], expected.left);
  EXPECT_DOUBLE_EQ(v[1], expected.right);
}

TEST(NeatGenomeExport, CommentWordsFitLoadNetworksBuffer) {
  // CEPuckNEATController::LoadNetwork reads the words before "genomestart" into char[20]
  std::istringstream in(neat_genome_text(distinct_weights()));
  for (std::string word; in >> word && word != "genomestart";) EXPECT_LT(word.size(), 20u) << word;
}

}  // namespace
}  // namespace automode
