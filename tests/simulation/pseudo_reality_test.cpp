// Pseudo-reality (protocol-and-analysis.md §4.1): each perturbation of the world model does what
// its row of the table says, the default perturbation is the design model bit for bit, the
// pre-run lasts 20 s and is not scored, and the profile file round-trips with field errors.
#include "simulation/pseudo_reality.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <numbers>
#include <set>
#include <sstream>

#include "core/fsm/reference_fsms.h"
#include "simulation/epuck_geometry.h"
#include "simulation/sensor_models.h"
#include "test_worlds.h"

namespace automode {
namespace {

using testing::builtin;
using testing::make_task;

SimulationOptions noise_free(std::vector<Pose> poses) {
  SimulationOptions o;
  o.sensor_noise = 0;
  o.wheel_noise_sd = 0;
  o.initial_poses = std::move(poses);
  return o;
}

Design constant(WheelCommand c) {
  return Design::from_function([c](int, const ReferenceModel12&, RandomStream&) { return c; });
}

Design fsm(const std::string& text) {
  auto d = parse_design(text);
  EXPECT_TRUE(d.ok()) << (d.ok() ? "" : d.error().message);
  return *d;
}

std::unique_ptr<Simulation> start(const World& w, const Design& d, const SimulationOptions& o, uint64_t seed = 1) {
  auto s = Simulation::create(w, d, seed, o);
  EXPECT_TRUE(s.ok()) << (s.ok() ? "" : s.error().message);
  return s.ok() ? std::move(*s) : nullptr;
}

double deg(double d) { return d * std::numbers::pi / 180; }

// ---------------------------------------------------------------------------------------------
// The design model is untouched

// State hashes of the design model (recorded with engine 0.3.0, whose contacts changed every run;
// 0.1.0–0.2.0 had the hashes of commit 213a544, before the perturbations existed): the default
// perturbation, and one that spells out the design model's own values, change nothing.
TEST(PseudoReality, DefaultPerturbationLeavesRunsBitIdentical) {
  struct Golden {
    const char* task;
    int fsm;
    uint64_t seed;
    uint64_t hash;
  };
  const Golden golden[] = {
      {"sca", 4, 1, 0xf4f245a5a01309f9ULL},         {"lcn", 2, 7, 0x447cffe32138fbfaULL},
      {"cfa", 4, 7, 0xe66f8245afb95241ULL},         {"spc", 2, 1, 0x522d53bb338ba9b5ULL},
      {"aac", 4, 1, 0x841e00dcff067c17ULL},         {"aac", 2, 7, 0x9ceccb563ee93212ULL},
      {"aggregation", 4, 7, 0x2fcbbc5189812db6ULL}, {"foraging", 2, 1, 0x1dd540556f52eae4ULL},
  };
  const Design f4 = fsm(kF4Fsm), fig2 = fsm(kFig2Fsm);
  for (const Golden& g : golden) {
    const World world(builtin(g.task));
    const Design& d = g.fsm == 4 ? f4 : fig2;
    SimulationOptions explicit_model;
    explicit_model.perturbation = ModelPerturbation{};
    explicit_model.perturbation.proximity_noise = 0.05;
    explicit_model.perturbation.light_noise = 0.05;
    explicit_model.perturbation.ground_noise = 0.05;
    explicit_model.perturbation.ground_gray = kLuminanceGray;
    explicit_model.perturbation.rab_loss_probability = world.task.rab.loss_probability;
    for (const SimulationOptions& o : {SimulationOptions{}, explicit_model}) {
      auto r = evaluate_run(world, d, g.seed, o);
      ASSERT_TRUE(r.ok()) << r.error().message;
      EXPECT_EQ(r->state_hash, g.hash) << g.task << " F" << g.fsm << " seed " << g.seed;
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Wheels

// From one tick of motion: v = |Δp|/dt, ω = Δθ/dt, so g_l = (v − ω·L/2)/v_cmd, g_r = (v + ω·L/2)/v_cmd.
std::pair<double, double> measured_gains(const Pose& before, const Pose& after, double command) {
  const double v = std::hypot(after.x - before.x, after.y - before.y) / 0.1;
  const double omega = wrap_signed(after.theta - before.theta) / 0.1;
  return {(v - omega * epuck::kWheelDistance / 2) / command, (v + omega * epuck::kWheelDistance / 2) / command};
}

TEST(PseudoReality, WheelGainsArePerRobotPerRunAndBendTrajectories) {
  const World world(make_task(3, 10, 8.0));
  const Design d = constant({0.1, 0.1});
  const std::vector<Pose> poses = {{-2, 0, 0}, {0, 2, 0}, {2, -2, 0}};
  SimulationOptions o = noise_free(poses);
  o.perturbation.wheel_gain_min = 0.95;
  o.perturbation.wheel_gain_max = 1.05;
  auto gains_of = [&](uint64_t seed) {
    auto s = start(world, d, o, seed);
    s->step();  // tick 1: zero command
    std::vector<Pose> before(s->poses().begin(), s->poses().end());
    s->step();
    std::vector<double> g;
    for (int i = 0; i < 3; ++i) {
      auto [l, r] = measured_gains(before[i], s->poses()[i], 0.1);
      g.push_back(l);
      g.push_back(r);
    }
    // and the next tick applies the same gains: they are per run, not per tick
    before.assign(s->poses().begin(), s->poses().end());
    s->step();
    for (int i = 0; i < 3; ++i) {
      auto [l, r] = measured_gains(before[i], s->poses()[i], 0.1);
      EXPECT_NEAR(l, g[2 * i], 1e-9);
      EXPECT_NEAR(r, g[2 * i + 1], 1e-9);
    }
    return g;
  };
  const std::vector<double> g1 = gains_of(1);
  std::set<double> distinct;
  for (double g : g1) {
    EXPECT_GE(g, 0.95 - 1e-9);
    EXPECT_LE(g, 1.05 + 1e-9);
    distinct.insert(std::round(g * 1e9));
  }
  EXPECT_EQ(distinct.size(), 6u) << "every wheel of every robot has its own gain";
  EXPECT_EQ(gains_of(1), g1) << "the gains come from the run seed";
  EXPECT_NE(gains_of(2), g1) << "and differ from run to run";

  // the design model drives straight; the perturbed robot curves
  auto straight = start(world, d, noise_free(poses));
  auto bent = start(world, d, o);
  while (straight->step()) bent->step();
  EXPECT_NEAR(straight->poses()[0].y, 0.0, 1e-12);
  EXPECT_GT(std::fabs(bent->poses()[0].y), 1e-3);
}

// ---------------------------------------------------------------------------------------------
// Proximity

// A neighbour at 236.25° (sensor 5's ARGoS ray; its label is 270°): only the cast ray sees it.
TEST(PseudoReality, ProximityRaysAreCastAtArgosAngles) {
  const World world(make_task(2, 10, 0.66));
  const Design d = constant({0, 0});
  const double centre = 0.085;  // gap 0.014 m from the ray origin; 0.0376 m from the 210° ray's line
  const double phi = deg(236.25);
  const std::vector<Pose> poses = {{0, 0, 0}, {centre * std::cos(phi), centre * std::sin(phi), 0}};
  auto labelled = start(world, d, noise_free(poses));
  labelled->step();
  for (double p : labelled->readings(0).proximity) EXPECT_DOUBLE_EQ(p, 0.0);

  SimulationOptions cast = noise_free(poses);
  cast.perturbation.proximity_cast_angles = true;
  auto s = start(world, d, cast);
  for (int k = 0; k < 8; ++k) EXPECT_NEAR(s->proximity_ray_angles()[k], wrap_signed(deg(11.25 + 45 * k)), 1e-15);
  s->step();
  const double gap = centre - epuck::kRadius - epuck::kProxRingRadius;
  for (int k = 0; k < 8; ++k)
    EXPECT_NEAR(s->readings(0).proximity[k], k == 5 ? proximity_response(gap) : 0.0, 1e-12) << "sensor " << k;
  EXPECT_GT(s->readings(0).proximity[5], 0.5);
}

TEST(PseudoReality, ProximityGainsScaleEachSensor) {
  const World world(make_task(2, 10, 0.66));
  const Design d = constant({0, 0});
  // the neighbour straight along the 90° sensor's ray, gap 0.01 m
  const std::vector<Pose> poses = {{0, 0, 0}, {0, epuck::kProxRingRadius + 0.01 + epuck::kRadius, 0}};
  SimulationOptions o = noise_free(poses);
  o.perturbation.proximity_gain_min = 0.8;
  o.perturbation.proximity_gain_max = 1.2;
  std::set<double> gains;
  for (uint64_t seed = 1; seed <= 5; ++seed) {
    auto s = start(world, d, o, seed);
    s->step();
    const double g = s->readings(0).proximity[2] / proximity_response(0.01);
    EXPECT_GE(g, 0.8);
    EXPECT_LE(g, 1.2);
    gains.insert(g);
  }
  EXPECT_EQ(gains.size(), 5u);
}

// ---------------------------------------------------------------------------------------------
// Noise levels, light and ground

struct Extremes {
  double lo = 1e9, hi = -1e9;
  void add(double v) { lo = std::min(lo, v), hi = std::max(hi, v); }
};

TEST(PseudoReality, EachSensorHasItsOwnNoise) {
  const World world(make_task(1, 300, 0.66));  // gray floor, no light, nothing in reach
  const Design d = constant({0, 0});
  SimulationOptions o = noise_free({{0, 0, 0}});
  o.perturbation.proximity_noise = 0.10;
  o.perturbation.light_noise = 0.10;
  o.perturbation.ground_noise = 0.08;
  o.perturbation.ground_gray = 0.45;
  auto s = start(world, d, o);
  Extremes prox, light, ground;
  while (s->step()) {
    for (double p : s->readings(0).proximity) prox.add(p);
    for (double l : s->readings(0).light) light.add(l);
    for (double g : s->readings(0).ground) ground.add(g);
  }
  // free space: max(0, U(−ν, ν)) over 24 000 draws reaches near ν
  EXPECT_LE(prox.hi, 0.10);
  EXPECT_GT(prox.hi, 0.099);
  EXPECT_LE(light.hi, 0.10);
  EXPECT_GT(light.hi, 0.099);
  // gray 0.45 ± 0.08
  EXPECT_GE(ground.lo, 0.45 - 0.08);
  EXPECT_LE(ground.hi, 0.45 + 0.08);
  EXPECT_LT(ground.lo, 0.45 - 0.079);
  EXPECT_GT(ground.hi, 0.45 + 0.079);
}

TEST(PseudoReality, GroundReadsTheProfileGrayAndLeavesPatchesAlone) {
  const std::string patch = R"("patches": [{"shape": "circle", "center": [0.5, 0], "radius": 0.2, "color": "black"},
                                           {"shape": "circle", "center": [-0.5, 0], "radius": 0.2, "color": "white"}])";
  const World world(make_task(3, 10, 0.66, patch));
  const Design d = constant({0, 0});
  SimulationOptions o = noise_free({{0, 0, 0}, {0.5, 0, 0}, {-0.5, 0, 0}});
  o.perturbation.ground_gray = 0.45;
  auto s = start(world, d, o);
  s->step();
  for (double g : s->readings(0).ground) EXPECT_EQ(g, 0.45);
  for (double g : s->readings(1).ground) EXPECT_EQ(g, kLuminanceBlack);
  for (double g : s->readings(2).ground) EXPECT_EQ(g, kLuminanceWhite);
}

TEST(PseudoReality, LightIntensityIsScaled) {
  const std::string light = R"("lights": [{"position": [0, 1.25, 0.75], "intensity": 2}])";
  const World world(make_task(1, 10, 0.66, light));
  const Design d = constant({0, 0});
  const std::vector<Pose> pose = {{0, 0, std::numbers::pi / 2}};
  auto design_model = start(world, d, noise_free(pose));
  SimulationOptions o = noise_free(pose);
  o.perturbation.light_intensity_factor = 0.9;
  auto dimmed = start(world, d, o);
  design_model->step();
  dimmed->step();
  const double D = std::sqrt(1.25 * 1.25 + 0.75 * 0.75);
  const double ratio = light_factor(D, 1.8) / light_factor(D, 2.0);
  EXPECT_LT(ratio, 0.95);
  int lit = 0;
  for (int k = 0; k < 8; ++k) {
    EXPECT_NEAR(dimmed->readings(0).light[k], design_model->readings(0).light[k] * ratio, 1e-12);
    lit += design_model->readings(0).light[k] > 0;
  }
  EXPECT_GE(lit, 3);
}

// ---------------------------------------------------------------------------------------------
// Range and bearing

TEST(PseudoReality, RabLossRateIsTheProfileValue) {
  const World world(make_task(2, 1000, 0.66));  // the task says 0.85
  const Design d = constant({0, 0});
  SimulationOptions o = noise_free({{-0.1, 0, 0}, {0.1, 0.05, 0}});
  o.perturbation.rab_loss_probability = 0.90;
  auto s = start(world, d, o, 7);
  int received = 0, ticks = 0;
  while (s->step()) {
    received += s->processing(0).neighbours() + s->processing(1).neighbours();
    ticks += 2;
  }
  EXPECT_NEAR(static_cast<double>(received) / ticks, 0.10, 0.01);  // 20 000 draws: sd 0.0021
}

TEST(PseudoReality, RabRangeHasAPerRobotBiasAndNoise) {
  const World world(make_task(2, 300, 0.66, "", 0.0));
  const Design d = constant({0, 0});
  const std::vector<Pose> poses = {{-0.2, 0, 0.3}, {0.2, 0, -0.4}};  // 0.4 m: a 33 cm gap
  SimulationOptions biased = noise_free(poses);
  biased.perturbation.rab_range_bias_min_cm = -5;
  biased.perturbation.rab_range_bias_max_cm = 5;
  auto s = start(world, d, biased);
  s->step();
  const double bias0 = s->processing(0).current_packets()[0].range_cm - 33;
  const double bias1 = s->processing(1).current_packets()[0].range_cm - 33;
  EXPECT_LE(std::fabs(bias0), 5.0);
  EXPECT_LE(std::fabs(bias1), 5.0);
  EXPECT_GT(std::fabs(bias0 - bias1), 1e-6) << "each receiver has its own bias";
  while (s->step()) EXPECT_NEAR(s->processing(0).current_packets()[0].range_cm, 33 + bias0, 1e-9);

  SimulationOptions noisy = biased;
  noisy.rab_range_noise_cm = 5;
  noisy.rab_bearing_noise_rad = 0.15;
  auto n = start(world, d, noisy);
  const double bearing0 = wrap_signed(0 - 0.3);  // robot 2 straight east of robot 1
  double sum = 0, sum2 = 0, bsum2 = 0;
  int count = 0;
  while (n->step()) {
    const RabPacket p = n->processing(0).current_packets()[0];
    const double e = p.range_cm - 33 - bias0;
    sum += e;
    sum2 += e * e;
    const double b = wrap_signed(p.bearing - bearing0);
    bsum2 += b * b;
    ++count;
  }
  const double mean = sum / count;
  EXPECT_NEAR(mean, 0.0, 0.4);  // 3000 draws of sd 5: sd of the mean 0.09
  EXPECT_NEAR(std::sqrt(sum2 / count - mean * mean), 5.0, 0.3);
  EXPECT_NEAR(std::sqrt(bsum2 / count), 0.15, 0.01);
}

// ---------------------------------------------------------------------------------------------
// Pre-run

TEST(PseudoReality, PreRunLasts200TicksOfExplorationAndIsNotScored) {
  const TaskDefinition task = builtin("aac");
  const World world(task);
  auto options = pseudo_reality_options(default_pseudo_reality(), task);
  ASSERT_TRUE(options.ok()) << options.error().message;
  EXPECT_EQ(options->perturbation.warmup_ticks, 200);

  // the warm-up is the Exploration design run for 200 ticks in the same perturbed world
  const Design f4 = fsm(kF4Fsm);
  auto warmed = start(world, f4, *options, 3);
  EXPECT_EQ(warmed->tick(), 0);
  SimulationOptions no_prerun = *options;
  no_prerun.perturbation.warmup_ticks = 0;
  const Design explorer = fsm("--nstates 1 --s0 0 --rwm0 50");
  auto explore = start(world, explorer, no_prerun, 3);
  auto placed = start(world, f4, no_prerun, 3);
  for (int t = 0; t < 200; ++t) explore->step();
  for (int i = 0; i < task.robot_count; ++i) {
    EXPECT_EQ(warmed->poses()[i].x, explore->poses()[i].x) << "robot " << i + 1;
    EXPECT_EQ(warmed->poses()[i].y, explore->poses()[i].y);
    EXPECT_EQ(warmed->poses()[i].theta, explore->poses()[i].theta);
    EXPECT_EQ(warmed->states()[i], 0);
  }
  double moved = 0;
  for (int i = 0; i < task.robot_count; ++i)
    moved += std::hypot(warmed->poses()[i].x - placed->poses()[i].x, warmed->poses()[i].y - placed->poses()[i].y);
  // (not far: with proximity noise 0.10 Exploration turns away from spurious obstacles ~29 % of steps)
  EXPECT_GT(moved / task.robot_count, 0.05) << "200 ticks of exploration move the robots away from their placement";
  explore->step();
  EXPECT_NE(warmed->poses()[0].x, explore->poses()[0].x) << "201 ticks are not 200";

  // the objective sees exactly the T scored ticks, the first starting where the pre-run ended
  int callbacks = 0;
  std::vector<Pose> first;
  auto measure = task.objective.definition->start(task.robot_count, task.ticks());
  auto r = evaluate_pseudo_reality(world, f4, 3, default_pseudo_reality(), [&](const Simulation& s) {
    if (++callbacks == 1) first.assign(s.poses().begin(), s.poses().end());
    measure->observe(s.tick(), s.poses());
  });
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(callbacks, 1200);
  EXPECT_EQ(r->ticks, 1200);
  for (int i = 0; i < task.robot_count; ++i) EXPECT_EQ(first[i].x, warmed->poses()[i].x);
  EXPECT_EQ(measure->finish().value, r->score);
  EXPECT_GT(r->score, 0);
}

TEST(PseudoReality, RunsAreReproducibleFromTheSeed) {
  const World world(builtin("aac"));
  const Design f4 = fsm(kF4Fsm);
  auto a = evaluate_pseudo_reality(world, f4, 11, default_pseudo_reality());
  auto b = evaluate_pseudo_reality(world, f4, 11, default_pseudo_reality());
  auto c = evaluate_pseudo_reality(world, f4, 12, default_pseudo_reality());
  auto sim = evaluate_run(world, f4, 11);
  ASSERT_TRUE(a.ok() && b.ok() && c.ok() && sim.ok());
  EXPECT_EQ(a->state_hash, b->state_hash);
  EXPECT_EQ(a->score, b->score);
  EXPECT_NE(a->state_hash, c->state_hash);
  EXPECT_NE(a->state_hash, sim->state_hash);
  // in parallel too
  auto options = pseudo_reality_options(default_pseudo_reality(), world.task);
  ASSERT_TRUE(options.ok());
  auto runs = evaluate_seeds(world, f4, {12, 11}, 2, *options);
  ASSERT_TRUE(runs[0].ok() && runs[1].ok());
  EXPECT_EQ(runs[1]->state_hash, a->state_hash);
  EXPECT_EQ(runs[0]->state_hash, c->state_hash);
}

TEST(PseudoReality, APreRunWithoutADesignIsRefused) {
  const World world(make_task(1, 10, 0.66));
  SimulationOptions o;
  o.perturbation.warmup_ticks = 5;
  auto s = Simulation::create(world, constant({0, 0}), 1, o);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message.find("pre-run"), std::string::npos);
}

// ---------------------------------------------------------------------------------------------
// Profile file

TEST(PseudoRealityProfile, DefaultHasTheValuesOfTheSpecTable) {
  const PseudoRealityProfile& p = default_pseudo_reality();
  EXPECT_EQ(p.wheel_noise_sd, 0.10);
  EXPECT_EQ(p.wheel_gain_min, 0.95);
  EXPECT_EQ(p.wheel_gain_max, 1.05);
  EXPECT_TRUE(p.proximity_cast_angles);
  EXPECT_EQ(p.proximity_noise, 0.10);
  EXPECT_EQ(p.proximity_gain_min, 0.8);
  EXPECT_EQ(p.proximity_gain_max, 1.2);
  EXPECT_EQ(p.light_noise, 0.10);
  EXPECT_EQ(p.light_intensity_factor, 0.9);
  EXPECT_EQ(p.ground_noise, 0.08);
  EXPECT_EQ(p.ground_gray, 0.45);
  EXPECT_EQ(p.rab_loss_probability, 0.90);
  EXPECT_EQ(p.rab_range_noise_cm, 5);
  EXPECT_EQ(p.rab_bearing_noise_rad, 0.15);
  EXPECT_EQ(p.rab_range_bias_min_cm, -5);
  EXPECT_EQ(p.rab_range_bias_max_cm, 5);
  EXPECT_EQ(p.prerun_s, 20);
  EXPECT_EQ(p.prerun_fsm, "--nstates 1 --s0 0 --rwm0 50");
}

TEST(PseudoRealityProfile, ShippedDefaultFileEqualsTheBuiltInProfile) {
  const std::string path = std::string(AUTOMODE_SOURCE_DIR) + "/resources/pseudo-reality/default.json";
  auto p = load_pseudo_reality_profile(path);
  ASSERT_TRUE(p.ok()) << p.error().message;
  EXPECT_TRUE(*p == default_pseudo_reality());
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), pseudo_reality_profile_json(default_pseudo_reality()));
  auto builtin_profile = load_pseudo_reality_profile("default");
  ASSERT_TRUE(builtin_profile.ok());
  EXPECT_TRUE(*builtin_profile == default_pseudo_reality());
}

TEST(PseudoRealityProfile, JsonRoundTrip) {
  PseudoRealityProfile p;
  p.name = "harsh";
  p.description = "more of everything";
  p.wheel_noise_sd = 0.2;
  p.wheel_gain_min = 0.9;
  p.wheel_gain_max = 1.1;
  p.proximity_cast_angles = false;
  p.proximity_noise = 0.123456789012345;
  p.proximity_gain_min = 0.5;
  p.proximity_gain_max = 1.5;
  p.light_noise = 0.2;
  p.light_intensity_factor = 0.7;
  p.ground_noise = 0.1;
  p.ground_gray = 0.4;
  p.rab_loss_probability = 0.95;
  p.rab_range_noise_cm = 7.5;
  p.rab_bearing_noise_rad = 0.3;
  p.rab_range_bias_min_cm = -8;
  p.rab_range_bias_max_cm = 2;
  p.prerun_s = 10;
  p.prerun_fsm = "--nstates 1 --s0 0 --rwm0 20";
  auto back = parse_pseudo_reality_profile(pseudo_reality_profile_json(p), "harsh.json");
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_TRUE(*back == p);
  auto d = parse_pseudo_reality_profile(pseudo_reality_profile_json(default_pseudo_reality()), "d.json");
  ASSERT_TRUE(d.ok());
  EXPECT_TRUE(*d == default_pseudo_reality());
}

// each bad profile is refused with the source and the field path in the message
TEST(PseudoRealityProfile, ErrorsNameTheField) {
  const nlohmann::json good = nlohmann::json::parse(pseudo_reality_profile_json(default_pseudo_reality()));
  struct Case {
    std::string pointer;  // JSON pointer of the field to change ("" with remove = false: whole document)
    nlohmann::json value;
    bool remove;
    std::string expected;  // substring of the message
  };
  const std::vector<Case> cases = {
      {"/rab/loss_probability", nullptr, true, "field rab.loss_probability: missing"},
      {"/rab/loss_probability", 1.5, false, "field rab.loss_probability: expected a number in [0, 1], got 1.5"},
      {"/wheels/noise_sd", "0.1", false, "field wheels.noise_sd: expected a number"},
      {"/wheels/gain", {1.05, 0.95}, false, "field wheels.gain: expected [min, max]"},
      {"/proximity/gain", 1.0, false, "field proximity.gain: expected [min, max]"},
      {"/proximity/rays", "uniform", false, "field proximity.rays: expected \"argos-cast\" or \"labelled\""},
      {"/light/colour", 1, false, "field light.colour: unknown field"},
      {"/ground/noise", -0.1, false, "field ground.noise: expected a number in [0, 1]"},
      {"/format", "automode-studio-pseudo-reality/2", false, "field format: expected \"automode-studio-pseudo-reality/1\""},
      {"/initial_condition/prerun_fsm", "--nstates 1 --s0 0", false, "field initial_condition.prerun_fsm: "},
      {"/initial_condition/prerun_s", -1, false, "field initial_condition.prerun_s"},
      {"/rab", 0.9, false, "field rab: expected an object"},
  };
  for (const Case& c : cases) {
    nlohmann::json j = good;
    const nlohmann::json::json_pointer ptr(c.pointer);
    if (c.remove) j[ptr.parent_pointer()].erase(ptr.back());
    else j[ptr] = c.value;
    auto p = parse_pseudo_reality_profile(j.dump(), "bad.json");
    ASSERT_FALSE(p.ok()) << c.pointer;
    EXPECT_EQ(p.error().message.rfind("bad.json: ", 0), 0u) << p.error().message;
    EXPECT_NE(p.error().message.find(c.expected), std::string::npos) << p.error().message;
  }
  auto broken = parse_pseudo_reality_profile("{\"format\": ", "broken.json");
  ASSERT_FALSE(broken.ok());
  EXPECT_NE(broken.error().message.find("broken.json: line 1, column 12: malformed JSON"), std::string::npos)
      << broken.error().message;
  auto huge = parse_pseudo_reality_profile("{\"format\": 1e999}", "huge.json");  // issue 14 F2
  ASSERT_FALSE(huge.ok());
  EXPECT_NE(huge.error().message.find("huge.json: line 1, column 12: number out of range"), std::string::npos)
      << huge.error().message;
  auto missing = load_pseudo_reality_profile("/nonexistent/profile.json");
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().message.find("/nonexistent/profile.json"), std::string::npos);
}

}  // namespace
}  // namespace automode
