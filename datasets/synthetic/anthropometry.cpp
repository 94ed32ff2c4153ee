#include "datasets/synthetic/anthropometry.hpp"

#include <cmath>
#include <stdexcept>

// Model: every dimension is  ratio * stature * (BMI / BMI_ref)^beta.
//  - Segment lengths and seated heights scale with stature alone (beta = 0). Ratios for the
//    limb segments are Drillis & Contini (1966) as tabulated in Winter, "Biomechanics and Motor
//    Control of Human Movement": upper arm 0.186 H, forearm 0.146 H, hand 0.108 H, thigh 0.245 H,
//    shank 0.246 H, foot 0.152 H, head height 0.130 H.
//  - Seated heights and trunk breadths/depths: ratios of the means of the 2012 US Army survey
//    ANSUR II (Gordon et al. 2014, "2012 Anthropometric Survey of U.S. Army Personnel: Methods
//    and Summary Statistics") to its mean stature, per sex, rounded to three digits (women: mean
//    stature 162.9 cm, mean BMI 25.5; men: 175.6 cm, 27.7). E.g. sitting height 0.523 H,
//    cervicale height sitting 0.396 H, acromion height sitting 0.345 H.
//  - beta is ours, not a survey regression: skeletal breadths barely change with body fat
//    (biacromial 0.1), soft-tissue breadths more (chest 0.35, hips 0.45) and depths most (chest
//    0.55, waist 0.9), following the ordering of the weight correlations in ANSUR II.
// The lower edge of the back skin (top of the gluteal region, about S2) and the waist height are
// placed from the vertebral levels they mark; see procedural_body.cpp.

namespace bathbench {
namespace {

struct SexRatios {
  double bmi_ref;
  double biacromial, chest_breadth, chest_depth, waist_breadth, waist_depth, hip_sitting,
      buttock_depth, neck_circ, head_breadth, head_length, upper_arm_circ, forearm_circ, thigh_circ,
      calf_circ, buttock_knee, popliteal;
};

constexpr SexRatios kFemale{25.5,  0.224, 0.168, 0.147, 0.177, 0.129, 0.240, 0.140, 0.200,
                            0.090, 0.115, 0.175, 0.150, 0.360, 0.225, 0.357, 0.245};
constexpr SexRatios kMale{27.7,  0.237, 0.184, 0.145, 0.182, 0.140, 0.215, 0.142, 0.216,
                          0.088, 0.112, 0.190, 0.160, 0.335, 0.220, 0.351, 0.250};

}  // namespace

Anthropometry anthropometry_for(const Subject& subject) {
  const double h = subject.stature_m;
  if (!(h >= 1.2 && h <= 2.2))
    throw std::invalid_argument("subject '" + subject.name + "': stature_m out of [1.2, 2.2]");
  if (!(subject.mass_kg >= 30.0 && subject.mass_kg <= 200.0))
    throw std::invalid_argument("subject '" + subject.name + "': mass_kg out of [30, 200]");
  if (subject.sex != "female" && subject.sex != "male")
    throw std::invalid_argument("subject '" + subject.name +
                                "': sex must be female or male, got '" + subject.sex + "'");
  const SexRatios& r = subject.sex == "female" ? kFemale : kMale;
  Anthropometry a;
  a.stature = h;
  a.bmi = subject.mass_kg / (h * h);
  const double q = a.bmi / r.bmi_ref;
  auto dim = [&](double ratio, double beta) { return ratio * h * std::pow(q, beta); };

  a.biacromial = dim(r.biacromial, 0.10);
  a.chest_breadth = dim(r.chest_breadth, 0.35);
  a.chest_depth = dim(r.chest_depth, 0.55);
  a.waist_breadth = dim(r.waist_breadth, 0.70);
  a.waist_depth = dim(r.waist_depth, 0.90);
  a.hip_breadth_sitting = dim(r.hip_sitting, 0.45);
  a.buttock_depth = dim(r.buttock_depth, 0.80);
  a.neck_circumference = dim(r.neck_circ, 0.40);
  a.head_breadth = dim(r.head_breadth, 0.0);
  a.head_length = dim(r.head_length, 0.0);
  a.head_height = 0.130 * h;
  a.upper_arm_circumference = dim(r.upper_arm_circ, 0.60);
  a.forearm_circumference = dim(r.forearm_circ, 0.40);
  a.thigh_circumference = dim(r.thigh_circ, 0.60);
  a.calf_circumference = dim(r.calf_circ, 0.45);

  a.sitting_height = 0.523 * h;
  a.cervicale_sitting = 0.396 * h;
  a.acromion_sitting = 0.345 * h;
  a.waist_sitting = 0.146 * h;
  a.buttock_top_sitting = 0.075 * h;
  a.back_length = a.cervicale_sitting - a.waist_sitting;

  a.upper_arm = 0.186 * h;
  a.forearm = 0.146 * h;
  a.hand = 0.108 * h;
  a.thigh = 0.245 * h;
  a.shank = 0.246 * h;
  a.foot = 0.152 * h;
  a.buttock_knee = r.buttock_knee * h;
  a.popliteal_height = r.popliteal * h;
  return a;
}

}  // namespace bathbench
