#include "datasets/io/untrusted_input.hpp"

#include <algorithm>
#include <filesystem>
#include <stdexcept>

namespace bathbench {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void refuse(const std::string& where, const std::string& entry,
                         const std::string& why) {
  throw std::runtime_error(where + ": " + shown_entry(entry) + " " + why);
}

// Whether `inner` is `outer` or below it; both canonical.
bool inside(const fs::path& outer, const fs::path& inner) {
  const auto [o, i] = std::mismatch(outer.begin(), outer.end(), inner.begin(), inner.end());
  return o == outer.end();
}

const char* kind_of(fs::file_type type) {
  switch (type) {
    case fs::file_type::directory:
      return "a directory";
    case fs::file_type::fifo:
      return "a FIFO";
    case fs::file_type::block:
    case fs::file_type::character:
      return "a device";
    case fs::file_type::socket:
      return "a socket";
    default:
      return "of another kind";
  }
}

}  // namespace

std::string shown_entry(const std::string& entry) {
  std::string out = "'";
  for (std::size_t i = 0; i < entry.size() && i < 60; ++i) {
    const auto c = static_cast<unsigned char>(entry[i]);
    out.push_back(c >= 32 && c < 127 ? static_cast<char>(c) : '?');
  }
  if (entry.size() > 60) out += "...";
  return out + "'";
}

std::string confined_file(const std::string& folder, const std::string& entry,
                          const std::string& where) {
  if (entry.empty()) refuse(where, entry, "is empty: expected a file inside the folder");
  const fs::path relative(entry);
  if (relative.has_root_name() || relative.has_root_directory()) {
    refuse(where, entry, "is absolute: paths must stay inside the folder");
  }
  for (const fs::path& part : relative) {
    if (part == "..")
      refuse(where, entry, "has a '..' component: paths must stay inside the folder");
  }
  const fs::path path = fs::path(folder) / relative;
  std::error_code ec;
  const fs::path root = fs::canonical(folder, ec);
  if (ec) refuse(where, entry, "cannot be looked up: the folder " + folder + ": " + ec.message());
  const fs::file_status link = fs::symlink_status(path, ec);
  if (ec || !fs::exists(link)) refuse(where, entry, "does not exist (" + path.string() + ")");
  const fs::path resolved = fs::canonical(path, ec);
  if (ec) refuse(where, entry, "cannot be resolved (a broken symlink?): " + ec.message());
  if (!inside(root, resolved)) refuse(where, entry, "is a symlink that leads outside the folder");
  const fs::file_status status = fs::status(resolved, ec);
  if (ec || status.type() != fs::file_type::regular) {
    refuse(where, entry,
           std::string("is ") + kind_of(status.type()) + ": only regular files are read");
  }
  return path.string();
}

std::string not_json_message(const std::string& path, const std::string& text, std::size_t byte) {
  // nlohmann counts `byte` from 1, one past the character it stopped at.
  const std::size_t end = std::min(byte > 0 ? byte - 1 : 0, text.size());
  std::size_t line = 1, column = 1;
  for (std::size_t i = 0; i < end; ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return path + ": not valid JSON (syntax error at line " + std::to_string(line) + ", column " +
         std::to_string(column) + ")";
}

}  // namespace bathbench
