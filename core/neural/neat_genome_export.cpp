#include "core/neural/neat_genome_export.h"

#include "core/util/number_format.h"

namespace automode {

namespace {
// NEAT's node types and placements (src/NEAT/neat.h: SENSOR = 1, NEURON = 0; INPUT = 1, OUTPUT = 2, BIAS = 3)
constexpr int kSensor = 1, kNeuron = 0;
constexpr int kInput = 1, kOutput = 2, kBias = 3;
}  // namespace

std::string neat_genome_text(const EvoWeights& weights, int genome_id) {
  const std::string id = std::to_string(genome_id);
  // LoadNetwork reads words before `genomestart` into char[20] and skips /* … */: short words only
  std::string out = "/* AutoMoDe Studio EvoStick design */\n";
  out += "genomestart " + id + "\n";
  // the start genome's only trait; NEAT reads trait id and 8 parameters, unused by the perceptron
  out += "trait 1 0.1 0 0 0 0 0 0 0\n";
  for (int i = 0; i < kEvoInputs; ++i)
    out += "node " + std::to_string(neat_input_node(i)) + " 0 " + std::to_string(kSensor) + " " +
           std::to_string(i == kEvoInputs - 1 ? kBias : kInput) + "\n";
  for (int o = 0; o < 2; ++o)
    out += "node " + std::to_string(neat_output_node(o)) + " 0 " + std::to_string(kNeuron) + " " +
           std::to_string(kOutput) + "\n";
  for (int i = 0; i < kEvoInputs; ++i) {
    for (int o = 0; o < 2; ++o) {
      const std::string w = format_shortest(weights[o * kEvoInputs + i]);
      // gene trait in out weight recurrent innovation mutation_num enabled; NEAT's weight mutation
      // sets mutation_num to the weight, as in evolved genomes (misc/config/genome_aac)
      out += "gene 1 " + std::to_string(neat_input_node(i)) + " " + std::to_string(neat_output_node(o)) + " " + w +
             " 0 " + std::to_string(neat_innovation(i, o)) + " " + w + " 1\n";
    }
  }
  out += "genomeend " + id + "\n";
  return out;
}

}  // namespace automode
