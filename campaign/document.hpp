#pragma once
// Input files (scene and study files) in YAML or JSON, loaded into one JSON tree so that the
// layers above see a single data model; for YAML the line of every node is kept so that
// error messages can point into the file the user wrote.
//
// load_document() is the only place that touches untrusted bytes: it must never crash, hang
// or allocate without bound on any input, and every failure is an InputError naming the file.
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace fracsph::campaign {

// Limits on what an input file may be. A real scene file is a few kilobytes with a handful of
// nesting levels, so these only ever stop mistakes and hostile files (alias bombs).
inline constexpr std::size_t kMaxInputBytes = 4u * 1024u * 1024u;
inline constexpr std::size_t kMaxInputValues = 100000;
inline constexpr int kMaxInputDepth = 64;

struct Document {
  std::string path;
  bool is_yaml = false;
  nlohmann::json root;                 // always an object once loaded
  std::map<std::string, int> line_of;  // JSON Pointer -> 1-based line (YAML only)

  // Where a node is, for messages: "FILE:LINE" for YAML (the node's line, or the line of its
  // nearest ancestor that has one), "FILE at JSON Pointer /a/b" for JSON ("FILE" for "").
  [[nodiscard]] std::string where(const std::string& pointer) const;
  // The 1-based line behind where() for YAML; 0 for JSON or when no line is known.
  [[nodiscard]] int line(const std::string& pointer) const;
};

// One or more problems with an input file. Each message is a sentence that starts with the
// location ("scene.yaml:4: ..."); what() is all of them, one per line.
class InputError : public std::runtime_error {
 public:
  explicit InputError(std::vector<std::string> messages);
  explicit InputError(const std::string& message) : InputError(std::vector<std::string>{message}) {}
  [[nodiscard]] const std::vector<std::string>& messages() const { return messages_; }

 private:
  std::vector<std::string> messages_;
};

// Reads PATH: ".json" is parsed as JSON, anything else (".yaml", ".yml") as YAML.
// The top level must be a mapping. Throws InputError, never anything else.
Document load_document(const std::string& path);

// "/a/b" for the segments {"a", "b"}, with '~' and '/' escaped as RFC 6901 asks.
std::string json_pointer_append(const std::string& pointer, const std::string& segment);

}  // namespace fracsph::campaign
