#pragma once
// A sequence folder is data from elsewhere (issue 16): every path it names is confined to the
// folder, and messages about its files never echo their bytes. One place for both rules, used
// by every folder reader (datasets/sequence, datasets/recorded).
#include <cstddef>
#include <string>

namespace bathbench {

/// The file `entry` names inside `folder`, checked before anything opens it: a relative path
/// without `..`, resolving (symlinks followed) to a regular file inside the folder, so a FIFO,
/// device or directory is refused without open(). `where` names the entry for messages, e.g.
/// "out/seq/sequence.json: frames[3].cloud"; throws std::runtime_error starting with it.
/// Returns folder / entry.
std::string confined_file(const std::string& folder, const std::string& entry,
                          const std::string& where);

/// "PATH: not valid JSON (line L, column C)" for a syntax error at byte offset `byte` of
/// `text`: the position, never the text around it (nlohmann's what() quotes what it read).
std::string not_json_message(const std::string& path, const std::string& text, std::size_t byte);

/// An entry as a message may show it: up to 60 printable characters, quoted.
std::string shown_entry(const std::string& entry);

}  // namespace bathbench
