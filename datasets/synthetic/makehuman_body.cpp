#include <stdexcept>

#include "datasets/synthetic/body.hpp"

namespace bathbench {

std::unique_ptr<Body> load_makehuman_body(const std::string& spec, const Subject&) {
  throw std::runtime_error("makehuman: not implemented yet (" + spec + ")");
}

}  // namespace bathbench
