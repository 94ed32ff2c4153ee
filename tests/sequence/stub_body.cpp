// Used only while the bathbench_body library does not exist yet: the subject presets, and a
// make_body that refuses (tests use their own EllipsoidBody).
#include <stdexcept>

#include "datasets/synthetic/body.hpp"

namespace bathbench {

Subject subject_preset(const std::string& name) {
  if (name == "s1") return Subject{"s1", 1.60, 50.0, "female"};
  if (name == "s2") return Subject{"s2", 1.75, 70.0, "male"};
  throw std::invalid_argument("unknown subject '" + name + "' (expected s1 or s2)");
}

std::unique_ptr<Body> make_body(const std::string& spec, const Subject&) {
  throw std::invalid_argument("body '" + spec + "': bathbench_body is not built yet");
}

}  // namespace bathbench
