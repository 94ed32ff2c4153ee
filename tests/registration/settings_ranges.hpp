#pragma once
// Every numeric setting of a table rejects a value just outside its declared range, naming the
// key, the value and the range, and accepts both ends; a bool rejects what is not one; a choice
// accepts each of its values and refuses another. Shared by the backends' bad-input test and the
// pipeline's settings test.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "algorithms/registration/settings.hpp"

namespace bathbench::test {

inline void expect_every_range_enforced(SettingsTable& table) {
  for (const auto& setting : table.all()) {
    SCOPED_TRACE(setting.name + " (" + setting.range + ")");
    if (setting.type == "bool") {
      EXPECT_THROW(table.set(setting.name, "2"), std::invalid_argument);
      continue;
    }
    if (setting.type == "text") continue;  // free text has no range; its check is its backend's
    if (setting.type == "string") {        // one of a list: each allowed value set, another refused
      std::size_t start = 0;
      while (start <= setting.range.size()) {
        const std::size_t bar = std::min(setting.range.find('|', start), setting.range.size());
        EXPECT_NO_THROW(table.set(setting.name, setting.range.substr(start, bar - start)));
        start = bar + 1;
      }
      try {
        table.set(setting.name, "not-a-choice");
        ADD_FAILURE() << "accepted not-a-choice";
      } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("'" + setting.name + "'"), std::string::npos)
            << e.what();
      }
      table.set(setting.name, setting.default_value);
      continue;
    }
    ASSERT_TRUE(setting.type == "int" || setting.type == "double") << setting.type;
    const auto dots = setting.range.find("..");
    ASSERT_NE(dots, std::string::npos) << "no declared range";
    const std::string low = setting.range.substr(0, dots);
    const std::string high = setting.range.substr(dots + 2);
    const double span = std::stod(high) - std::stod(low);
    const double step = setting.type == "int" ? 1.0 : std::max(1e-12, 1e-3 * span);
    for (const double outside : {std::stod(low) - step, std::stod(high) + step}) {
      char text[64];
      std::snprintf(text, sizeof(text), setting.type == "int" ? "%.0f" : "%.17g", outside);
      try {
        table.set(setting.name, text);
        ADD_FAILURE() << "accepted " << text;
      } catch (const std::invalid_argument& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("'" + setting.name + "'"), std::string::npos) << what;
        EXPECT_NE(what.find(setting.range), std::string::npos) << what;
      }
    }
    EXPECT_NO_THROW(table.set(setting.name, low));
    EXPECT_NO_THROW(table.set(setting.name, high));
    table.set(setting.name, setting.default_value);
  }
}

}  // namespace bathbench::test
