#pragma once
// The explicit registry of backends (STYLE.md §2): register_all() names every one of them.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "algorithms/registration/backend.hpp"

namespace bathbench {

using BackendFactory = std::function<std::unique_ptr<Backend>()>;

struct BackendEntry {
  std::string name;
  BackendFactory make;
};

/// Every registered backend, in the order `list` shows them.
const std::vector<BackendEntry>& register_all();
/// A fresh backend with default settings; throws std::invalid_argument for an unknown name.
std::unique_ptr<Backend> make_backend(const std::string& name);
std::vector<std::string> backend_names();

}  // namespace bathbench
