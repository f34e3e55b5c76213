#include "simulation/pseudo_reality.h"

#include <cmath>
#include <fstream>
#include <initializer_list>
#include <sstream>
#include <string_view>

#include <nlohmann/json.hpp>

#include "core/util/json_document.h"
#include "core/util/message_text.h"
#include "core/util/number_format.h"
#include "core/util/text_file.h"

namespace automode {

namespace {

constexpr const char* kFormat = "automode-studio-pseudo-reality/1";

/// A profile field that is missing, of the wrong type or out of range.
struct FieldError {
  std::string path;
  std::string message;
};

std::string fmt(double v) { return format_shortest(v); }

/// Strict reading of one JSON object: every key known, every field present.
class Fields {
 public:
  Fields(const nlohmann::json& j, std::string path, std::initializer_list<std::string_view> keys)
      : j_(j), path_(std::move(path)) {
    if (!j.is_object()) throw FieldError{path_.empty() ? "(top level)" : path_, "expected an object, got " + std::string(j.type_name())};
    for (const auto& [key, value] : j.items()) {
      bool known = false;
      for (std::string_view k : keys) known = known || key == k;
      if (!known) throw FieldError{child(key), "unknown field"};
    }
  }
  std::string child(std::string_view key) const { return path_.empty() ? std::string(key) : path_ + "." + std::string(key); }
  const nlohmann::json& get(std::string_view key) const {
    auto it = j_.find(key);
    if (it == j_.end()) throw FieldError{child(key), "missing"};
    return *it;
  }
  double number(std::string_view key, double lo, double hi) const {
    const nlohmann::json& v = get(key);
    if (!v.is_number()) throw FieldError{child(key), "expected a number, got " + v.dump()};
    const double x = v.get<double>();
    if (!(x >= lo && x <= hi)) throw FieldError{child(key), "expected a number in [" + fmt(lo) + ", " + fmt(hi) + "], got " + fmt(x)};
    return x;
  }
  std::string string(std::string_view key) const {
    const nlohmann::json& v = get(key);
    if (!v.is_string()) throw FieldError{child(key), "expected a string, got " + v.dump()};
    return v.get<std::string>();
  }
  /// [min, max] with lo ≤ min ≤ max ≤ hi
  std::pair<double, double> range(std::string_view key, double lo, double hi) const {
    const nlohmann::json& v = get(key);
    const std::string expected = "expected [min, max] with " + fmt(lo) + " ≤ min ≤ max ≤ " + fmt(hi) + ", got " + message_excerpt(v.dump());
    if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number()) throw FieldError{child(key), expected};
    const double a = v[0].get<double>(), b = v[1].get<double>();
    if (!(lo <= a && a <= b && b <= hi)) throw FieldError{child(key), expected};
    return {a, b};
  }
  Fields object(std::string_view key, std::initializer_list<std::string_view> keys) const {
    return Fields(get(key), child(key), keys);
  }

 private:
  const nlohmann::json& j_;
  std::string path_;
};

PseudoRealityProfile read_profile(const nlohmann::json& j) {
  Fields top(j, "", {"format", "name", "description", "wheels", "proximity", "light", "ground", "rab", "initial_condition"});
  const std::string format = top.string("format");
  if (format != kFormat) throw FieldError{"format", "expected \"" + std::string(kFormat) + "\", got \"" + message_excerpt(format) + "\""};
  PseudoRealityProfile p;
  p.name = top.string("name");
  p.description = top.string("description");

  Fields wheels = top.object("wheels", {"noise_sd", "gain"});
  p.wheel_noise_sd = wheels.number("noise_sd", 0, 1);
  std::tie(p.wheel_gain_min, p.wheel_gain_max) = wheels.range("gain", 0.01, 10);

  Fields prox = top.object("proximity", {"rays", "noise", "gain"});
  const std::string rays = prox.string("rays");
  if (rays != "argos-cast" && rays != "labelled")
    throw FieldError{prox.child("rays"), "expected \"argos-cast\" or \"labelled\", got \"" + message_excerpt(rays) + "\""};
  p.proximity_cast_angles = rays == "argos-cast";
  p.proximity_noise = prox.number("noise", 0, 1);
  std::tie(p.proximity_gain_min, p.proximity_gain_max) = prox.range("gain", 0, 10);

  Fields light = top.object("light", {"noise", "intensity_factor"});
  p.light_noise = light.number("noise", 0, 1);
  p.light_intensity_factor = light.number("intensity_factor", 0, 100);

  Fields ground = top.object("ground", {"noise", "gray"});
  p.ground_noise = ground.number("noise", 0, 1);
  p.ground_gray = ground.number("gray", 0, 1);

  Fields rab = top.object("rab", {"loss_probability", "range_noise_cm", "bearing_noise_rad", "range_bias_cm"});
  p.rab_loss_probability = rab.number("loss_probability", 0, 1);
  p.rab_range_noise_cm = rab.number("range_noise_cm", 0, 100);
  p.rab_bearing_noise_rad = rab.number("bearing_noise_rad", 0, 10);
  std::tie(p.rab_range_bias_min_cm, p.rab_range_bias_max_cm) = rab.range("range_bias_cm", -100, 100);

  Fields init = top.object("initial_condition", {"prerun_s", "prerun_fsm"});
  p.prerun_s = init.number("prerun_s", 0, 3600);
  p.prerun_fsm = init.string("prerun_fsm");
  auto design = parse_design(p.prerun_fsm);
  if (!design) throw FieldError{init.child("prerun_fsm"), design.error().message};
  return p;
}

}  // namespace

const PseudoRealityProfile& default_pseudo_reality() {
  static const PseudoRealityProfile profile;
  return profile;
}

Expected<PseudoRealityProfile> parse_pseudo_reality_profile(const std::string& json_text, const std::string& source) {
  auto document = parse_json_document(json_text, source);
  if (!document) return document.error();
  const nlohmann::json& j = *document;
  try {
    return read_profile(j);
  } catch (const FieldError& e) {
    return Error{source + ": field " + e.path + ": " + e.message};
  }
}

std::string pseudo_reality_profile_json(const PseudoRealityProfile& p) {
  nlohmann::ordered_json j;
  j["format"] = kFormat;
  j["name"] = p.name;
  j["description"] = p.description;
  j["wheels"] = {{"noise_sd", p.wheel_noise_sd}, {"gain", {p.wheel_gain_min, p.wheel_gain_max}}};
  j["proximity"] = {{"rays", p.proximity_cast_angles ? "argos-cast" : "labelled"},
                    {"noise", p.proximity_noise},
                    {"gain", {p.proximity_gain_min, p.proximity_gain_max}}};
  j["light"] = {{"noise", p.light_noise}, {"intensity_factor", p.light_intensity_factor}};
  j["ground"] = {{"noise", p.ground_noise}, {"gray", p.ground_gray}};
  j["rab"] = {{"loss_probability", p.rab_loss_probability},
              {"range_noise_cm", p.rab_range_noise_cm},
              {"bearing_noise_rad", p.rab_bearing_noise_rad},
              {"range_bias_cm", {p.rab_range_bias_min_cm, p.rab_range_bias_max_cm}}};
  j["initial_condition"] = {{"prerun_s", p.prerun_s}, {"prerun_fsm", p.prerun_fsm}};
  return j.dump(2) + "\n";
}

Expected<PseudoRealityProfile> load_pseudo_reality_profile(const std::string& name_or_path) {
  if (name_or_path == "default") return default_pseudo_reality();
  auto text = read_text_file(name_or_path,
                             name_or_path + ": cannot read the pseudo-reality profile (expected \"default\" or a file)");
  if (!text) return text.error();
  return parse_pseudo_reality_profile(*text, name_or_path);
}

Expected<SimulationOptions> pseudo_reality_options(const PseudoRealityProfile& p, const TaskDefinition& task) {
  SimulationOptions o;
  o.wheel_noise_sd = p.wheel_noise_sd;
  o.rab_range_noise_cm = p.rab_range_noise_cm;
  o.rab_bearing_noise_rad = p.rab_bearing_noise_rad;
  ModelPerturbation& m = o.perturbation;
  m.wheel_gain_min = p.wheel_gain_min;
  m.wheel_gain_max = p.wheel_gain_max;
  m.proximity_cast_angles = p.proximity_cast_angles;
  m.proximity_noise = p.proximity_noise;
  m.proximity_gain_min = p.proximity_gain_min;
  m.proximity_gain_max = p.proximity_gain_max;
  m.light_noise = p.light_noise;
  m.light_intensity_factor = p.light_intensity_factor;
  m.ground_noise = p.ground_noise;
  m.ground_gray = p.ground_gray;
  m.rab_loss_probability = p.rab_loss_probability;
  m.rab_range_bias_min_cm = p.rab_range_bias_min_cm;
  m.rab_range_bias_max_cm = p.rab_range_bias_max_cm;
  m.warmup_ticks = static_cast<int>(std::lround(p.prerun_s / task.tick_s));
  if (m.warmup_ticks > 0) {
    auto design = parse_design(p.prerun_fsm);
    if (!design) return Error{"pseudo-reality profile " + p.name + ": prerun_fsm: " + design.error().message};
    m.warmup_design = std::make_shared<const Design>(std::move(*design));
  }
  return o;
}

Expected<EvaluationResult> evaluate_pseudo_reality(const World& world, const Design& design, uint64_t seed,
                                                   const PseudoRealityProfile& profile, const TickCallback& on_tick) {
  auto options = pseudo_reality_options(profile, world.task);
  if (!options) return options.error();
  return evaluate_run(world, design, seed, *options, on_tick);
}

}  // namespace automode
