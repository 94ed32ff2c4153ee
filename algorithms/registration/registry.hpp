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

/// Every registered backend, in the order `list` shows them: the built-in ones, then any added
/// with register_backend().
const std::vector<BackendEntry>& register_all();
/// Adds a backend after the built-in ones (tests, and a user's own variant in their own
/// executable); call it before anything runs. Throws std::invalid_argument on a taken name.
void register_backend(BackendEntry entry);
/// A fresh backend with default settings; throws std::invalid_argument for an unknown name.
std::unique_ptr<Backend> make_backend(const std::string& name);
std::vector<std::string> backend_names();

}  // namespace bathbench
