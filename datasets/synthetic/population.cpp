#include "datasets/synthetic/population.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <random>
#include <stdexcept>

#include "datasets/synthetic/portable_random.hpp"

// Stature and mass by sex and age: the US National Health and Nutrition Examination Survey
// 2015-2018, "Anthropometric Reference Data for Children and Adults: United States, 2015-2018"
// (Fryar, Carroll, Gu, Afful & Ogden, Vital Health Stat 3(46), 2021), means for the age groups
// 20-39, 40-59, 60-69, 70-79 and 80 and over (adults of 20 and over: 175.3 cm / 89.8 kg men,
// 161.3 cm / 77.5 kg women). These figures were entered from memory of the report's tables, not
// re-read for this change: check them against its height and weight tables before quoting them
// (they are rounded and may be off by about 1 cm / 2 kg). The spreads are ours, close to the
// survey's percentile spans: stature normal with SD 7.0 cm (men) and 6.5 cm (women); mass
// log-normal with a 0.20 log-SD (about 20 % CV). Stature and mass are drawn independently given sex
// and age (the survey's positive correlation is left out), then kept inside the body model's ranges
// (stature 1.40-2.05 m, mass 38-160 kg).

namespace bathbench {
namespace {

struct SurveyBand {
  double from_years;          ///< the band applies from this age up to the next band's
  double stature_m, mass_kg;  ///< means
};
constexpr std::array<SurveyBand, 5> kMen{
    {{0, 1.762, 89.6}, {40, 1.757, 92.4}, {60, 1.741, 90.1}, {70, 1.726, 86.3}, {80, 1.699, 78.8}}};
constexpr std::array<SurveyBand, 5> kWomen{
    {{0, 1.626, 76.8}, {40, 1.618, 80.2}, {60, 1.598, 78.4}, {70, 1.581, 75.6}, {80, 1.552, 67.9}}};
constexpr double kStatureSdMen = 0.070, kStatureSdWomen = 0.065, kMassLogSd = 0.20;

const SurveyBand& band_for(const std::array<SurveyBand, 5>& table, double age) {
  std::size_t i = 0;
  while (i + 1 < table.size() && age >= table[i + 1].from_years) ++i;
  return table[i];
}

}  // namespace

std::vector<Subject> sample_population(int count, uint64_t seed,
                                       const PopulationSettings& settings) {
  if (count < 1 || count > 999)
    throw std::invalid_argument("population: count must be in [1, 999], got " +
                                std::to_string(count));
  if (!(settings.female_share >= 0.0 && settings.female_share <= 1.0))
    throw std::invalid_argument("population: female_share must be in [0, 1]");
  double total = 0.0;
  for (const AgeBand& b : settings.bands) {
    if (!(b.min_years >= 18.0 && b.max_years <= 100.0 && b.min_years <= b.max_years) ||
        !(b.share > 0.0))
      throw std::invalid_argument("population: an age band must lie in [18, 100] with a share > 0");
    total += b.share;
  }
  if (settings.bands.empty() || std::abs(total - 1.0) > 1e-9)
    throw std::invalid_argument("population: the age bands' shares must sum to 1");

  std::mt19937_64 rng(seed);
  std::vector<Subject> out;
  for (int i = 0; i < count; ++i) {
    Subject s;
    char name[16];
    std::snprintf(name, sizeof name, "%02d", i + 1);
    s.name = settings.name_prefix + name;
    s.sex = uniform01(rng) < settings.female_share ? "female" : "male";
    const double pick = uniform01(rng);
    double acc = 0.0;
    const AgeBand* band = &settings.bands.back();
    for (const AgeBand& b : settings.bands) {
      acc += b.share;
      if (pick < acc) {
        band = &b;
        break;
      }
    }
    s.age_years =
        std::round(band->min_years + uniform01(rng) * (band->max_years - band->min_years));
    const bool female = s.sex == "female";
    const SurveyBand& survey = band_for(female ? kWomen : kMen, s.age_years);
    const double stature =
        survey.stature_m + (female ? kStatureSdWomen : kStatureSdMen) * standard_normal(rng);
    // Log-normal with the survey's mean: the median is mean * exp(-sd^2 / 2).
    const double mass = survey.mass_kg *
                        std::exp(kMassLogSd * standard_normal(rng) - 0.5 * kMassLogSd * kMassLogSd);
    s.stature_m = std::round(std::clamp(stature, 1.40, 2.05) * 1000.0) / 1000.0;
    s.mass_kg = std::round(std::clamp(mass, 38.0, 160.0) * 10.0) / 10.0;
    out.push_back(s);
  }
  return out;
}

}  // namespace bathbench
