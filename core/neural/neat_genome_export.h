#pragma once
/// EvoStick design → ARGoS3-NEAT genome text for `nn_rm_1dot1_controller` (design-methods.md §8.4),
/// laid out as demiurge-project/ARGoS3-NEAT:startgen/evostickstartgenes (25 sensor nodes, the 25th
/// the bias, 2 outputs, 50 genes).
#include <string>

#include "core/neural/evostick_network.h"

namespace automode {

/// NEAT node ids: input i (0..24, 24 = bias) is node i + 1, output o (0 = left, 1 = right) is node 26 + o.
inline constexpr int neat_input_node(int input) { return input + 1; }
inline constexpr int neat_output_node(int output) { return kEvoInputs + 1 + output; }
/// Innovation number of the gene carrying w[o·25 + i], as numbered in the start genome.
inline constexpr int neat_innovation(int input, int output) { return 2 * input + output + 1; }

/// The genome file: `genomestart id`, the start genome's trait line, 27 node lines, one gene line
/// per weight (ordered by input, then output, as in the start genome), `genomeend id`. Weights are
/// written with the shortest decimal text that reads back exactly.
std::string neat_genome_text(const EvoWeights& weights, int genome_id = 1);

}  // namespace automode
