// Sessions (bathbench.session/1): the shipped files parse, segments join smoothly and reach
// their targets, the drift is deterministic, starts at 0 and has the declared spread, bad
// sessions name the key.
#include <gtest/gtest.h>

#include <cmath>

#include "datasets/sequence/scenario.hpp"
#include "datasets/sequence/session.hpp"
#include "sequence_test_support.hpp"

namespace bathbench {
namespace {

std::string session_file(const std::string& name) {
  return test::source_path("scenarios/sessions/" + name + ".json");
}

const std::string kMinimal =
    R"({"format": "bathbench.session/1", "name": "n", "fps": 30.0, "segments": [)";

std::string parse_error(const std::string& segments, const std::string& rest = "",
                        const std::vector<std::string>& set = {}) {
  try {
    parse_scenario(kMinimal + segments + "]" + rest + "}", "bad.json", set);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

double angle_sum(const Posture& p) {
  return std::abs(p.flexion_deg) + std::abs(p.lateral_bend_deg) + std::abs(p.axial_twist_deg) +
         std::abs(p.trunk_recline_deg) + std::abs(p.arm_swing_deg);
}

TEST(Session, ShippedSessionsParseWithTheirLength) {
  const Scenario f = load_scenario(session_file("figure12"));
  EXPECT_TRUE(f.session);
  EXPECT_EQ(f.posture, "session");
  EXPECT_EQ(f.segments.size(), 6u);
  EXPECT_DOUBLE_EQ(f.duration_s, 30.0);
  EXPECT_EQ(f.frame_count(), 901);  // 30 s at 30 fps, both ends
  const Scenario b = load_scenario(session_file("bathing_60s"));
  EXPECT_DOUBLE_EQ(b.duration_s, 60.0);
  EXPECT_EQ(b.frame_count(), 1801);
  EXPECT_GT(b.drift.trunk_sigma_deg, 0.0);
  // Overrides work as for postures.
  const Scenario s2 = load_scenario(session_file("bathing_60s"), {"subject=s2", "fps=15"});
  EXPECT_EQ(s2.subject, "s2");
  EXPECT_EQ(s2.frame_count(), 901);
}

TEST(Session, SegmentsReachTheirTargetsAndHold) {
  Scenario s =
      load_scenario(session_file("figure12"), {"drift.trunk_sigma_deg=0", "drift.arm_sigma_deg=0"});
  // Start: slouched (held 2 s); then upright at 5 s, held to 7 s; tilt 10 deg at 10 s ...
  EXPECT_DOUBLE_EQ(posture_at(s, 0.0).flexion_deg, 15.0);
  EXPECT_DOUBLE_EQ(posture_at(s, 1.9).flexion_deg, 15.0);
  EXPECT_NEAR(angle_sum(posture_at(s, 5.0)), 0.0, 1e-12);
  EXPECT_NEAR(angle_sum(posture_at(s, 6.5)), 0.0, 1e-12);
  EXPECT_NEAR(posture_at(s, 10.0).lateral_bend_deg, 10.0, 1e-12);
  EXPECT_NEAR(posture_at(s, 16.0).axial_twist_deg, 15.0, 1e-12);
  EXPECT_NEAR(posture_at(s, 16.0).lateral_bend_deg, 0.0, 1e-12);  // tilt undone while twisting
  EXPECT_NEAR(posture_at(s, 21.0).flexion_deg, 14.0, 1e-12);
  EXPECT_NEAR(posture_at(s, 26.0).arm_swing_deg, 35.0, 1e-12);
  EXPECT_NEAR(angle_sum(posture_at(s, 30.0)), 0.0, 1e-12);
  EXPECT_NEAR(angle_sum(posture_at(s, 99.0)), 0.0, 1e-12);  // after the end: the last target
  // Halfway through a move: halfway between the targets (the easing is symmetric).
  EXPECT_NEAR(posture_at(s, 8.5).lateral_bend_deg, 5.0, 1e-12);
}

TEST(Session, SegmentsJoinWithoutAJumpOrAKink) {
  const Scenario s = load_scenario(session_file("figure12"));
  // Every junction: the posture is continuous and so is its rate (eased moves, smooth drift).
  const double h = 1e-4;
  for (double t0 = 2.0; t0 < 30.0; t0 += 5.0) {
    for (double t : {t0, t0 + 3.0}) {
      const Posture a = posture_at(s, t - h), b = posture_at(s, t), c = posture_at(s, t + h);
      const double left = (b.lateral_bend_deg - a.lateral_bend_deg) / h;
      const double right = (c.lateral_bend_deg - b.lateral_bend_deg) / h;
      EXPECT_LT(std::abs(c.flexion_deg - a.flexion_deg), 1e-2) << t;
      EXPECT_LT(std::abs(right - left), 0.05) << t;  // deg/s; a kink would be ~1 deg/s or more
    }
  }
}

TEST(Session, DriftStartsAtZeroIsDeterministicAndHasItsSpread) {
  DriftSettings d;
  d.trunk_sigma_deg = 1.0;
  d.pelvis_sigma_m = 0.002;
  d.tau_s = 2.0;
  Posture p0;
  add_drift(p0, d, 7, 0.0);
  EXPECT_EQ(p0.flexion_deg, 0.0);
  EXPECT_EQ(p0.sway_m.norm(), 0.0);
  EXPECT_EQ(p0.arm_swing_deg, 0.0);  // its sigma is 0: untouched
  Posture a, b, other;
  add_drift(a, d, 7, 12.3);
  add_drift(b, d, 7, 12.3);
  add_drift(other, d, 8, 12.3);
  EXPECT_EQ(a.flexion_deg, b.flexion_deg);
  EXPECT_NE(a.flexion_deg, other.flexion_deg);
  // Spread and memory over a long stretch, sampled at the knots: std near sigma (the estimate
  // over 1,000 correlation times has a standard error of ~2 %), lag-tau correlation near e^-1.
  const double span_s = 2000.0;
  const int n = static_cast<int>(span_s / kDriftKnotS);
  std::vector<double> x(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    Posture p;
    add_drift(p, d, 7, 1000.0 + i * kDriftKnotS);  // far from t = 0
    x[static_cast<std::size_t>(i)] = p.flexion_deg;
  }
  double mean = 0.0;
  for (double v : x) mean += v / n;
  double var = 0.0, cov = 0.0;
  const int lag = static_cast<int>(d.tau_s / kDriftKnotS);
  for (int i = 0; i < n; ++i) var += (x[i] - mean) * (x[i] - mean) / n;
  for (int i = 0; i + lag < n; ++i) cov += (x[i] - mean) * (x[i + lag] - mean) / (n - lag);
  EXPECT_NEAR(std::sqrt(var), d.trunk_sigma_deg, 0.07);  // ~3 standard errors
  EXPECT_NEAR(cov / var, std::exp(-1.0), 0.06);
}

TEST(Session, PostureScenariosAreUnchangedByTheSessionFields) {
  const Scenario tilt = load_scenario(test::source_path("scenarios/postures/tilt.json"));
  EXPECT_FALSE(tilt.session);
  EXPECT_TRUE(tilt.segments.empty());
  EXPECT_EQ(tilt.drift.trunk_sigma_deg, 0.0);
  // A posture scenario cannot have segments.
  try {
    parse_scenario(
        R"({"format": "bathbench.scenario/1", "name": "n", "posture": "p",
            "segments": [{"posture": "tilt", "amplitude_deg": 3, "duration_s": 1}]})",
        "x.json");
    ADD_FAILURE() << "segments accepted in a posture scenario";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("x.json: segments"), std::string::npos) << e.what();
  }
}

TEST(Session, BadSessionsNameTheKey) {
  const std::string tilt = R"({"posture": "tilt", "amplitude_deg": 5, "duration_s": 1})";
  EXPECT_NE(parse_error("").find("bad.json: segments: a session needs"), std::string::npos);
  EXPECT_NE(parse_error(R"({"posture": "squat", "duration_s": 1})").find("segments[0].posture"),
            std::string::npos);
  EXPECT_NE(
      parse_error(R"({"posture": "tilt", "amplitude_deg": 5})").find("segments[0].duration_s"),
      std::string::npos);
  EXPECT_NE(parse_error(tilt + R"(, {"posture": "tilt", "duration_s": 0})")
                .find("segments[1].duration_s: must be in"),
            std::string::npos);
  EXPECT_NE(parse_error(R"({"posture": "tilt", "duration_s": 1, "hold": 2})")
                .find("segments[0].hold: unknown key"),
            std::string::npos);
  EXPECT_NE(parse_error(R"({"posture": "upright", "amplitude_deg": 3, "duration_s": 1})")
                .find("segments[0].posture"),
            std::string::npos);
  EXPECT_NE(parse_error(tilt, R"(, "duration_s": 5)").find("duration_s: is computed"),
            std::string::npos);
  EXPECT_NE(parse_error(tilt, "", {"duration_s=5"}).find("duration_s: is computed"),
            std::string::npos);
  EXPECT_NE(parse_error(tilt, R"(, "motion": {"joint": "flexion", "amplitude_deg": 3})")
                .find("motion.joint"),
            std::string::npos);
  EXPECT_NE(parse_error(tilt, R"(, "drift": {"tau_s": 0})").find("drift.tau_s"), std::string::npos);
  EXPECT_EQ(parse_error(tilt), "");
}

}  // namespace
}  // namespace bathbench
