#include "campaign/document.hpp"

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <limits>
#include <memory>
#include <optional>
#include <set>
#include <sstream>
#include <string_view>

namespace fracsph::campaign {

namespace {

std::string join_lines(const std::vector<std::string>& lines) {
  std::string s;
  for (std::size_t i = 0; i < lines.size(); ++i) s += (i ? "\n" : "") + lines[i];
  return s;
}

// Messages are sentences; library texts come without the full stop.
std::string sentence(std::string s) {
  if (s.empty() || (s.back() != '.' && s.back() != '?' && s.back() != '!')) s += '.';
  return s;
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

bool ends_with_json(const std::string& path) {
  const std::string p = lower(path);
  return p.size() >= 5 && p.compare(p.size() - 5, 5, ".json") == 0;
}

// ---------------------------------------------------------------------------------------------
// Reading the bytes. Everything is checked before a parser sees the text, so that the parsers
// only ever get bounded, valid UTF-8 text.

struct Position {
  std::size_t line = 1, column = 1;
};

Position position_of(std::string_view text, std::size_t byte) {
  Position p;
  byte = std::min(byte, text.size());
  for (std::size_t i = 0; i < byte; ++i) {
    if (text[i] == '\n') {
      ++p.line;
      p.column = 1;
    } else {
      ++p.column;
    }
  }
  return p;
}

std::string read_bounded(const std::string& path) {
  std::error_code ec;
  const auto st = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(st)) throw InputError(path + ": no such file.");
  if (std::filesystem::is_directory(st)) throw InputError(path + ": is a directory, not a file.");
  // Only regular files: a device or FIFO (/dev/zero, a pipe) could stream without end.
  if (!std::filesystem::is_regular_file(st)) throw InputError(path + ": is not a regular file.");

  std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!f) throw InputError(path + ": cannot be opened (" + std::strerror(errno) + ").");

  // Read in chunks and stop past the limit rather than trusting the size reported up front:
  // the file may grow while we read it.
  std::string bytes;
  std::array<char, 65536> buf{};
  while (true) {
    const std::size_t n = std::fread(buf.data(), 1, buf.size(), f.get());
    bytes.append(buf.data(), n);
    if (bytes.size() > kMaxInputBytes)
      throw InputError(path + ": is larger than the limit of 4 MiB for an input file.");
    if (n < buf.size()) break;
  }
  if (std::ferror(f.get())) throw InputError(path + ": cannot be read (I/O error).");
  return bytes;
}

// Length of the UTF-8 sequence starting at s[i], or 0 if it is not valid UTF-8 (overlong forms,
// surrogates and code points past U+10FFFF are invalid too).
std::size_t utf8_sequence_length(std::string_view s, std::size_t i) {
  const auto b = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char c = b(i);
  if (c < 0x80) return 1;
  std::size_t len = 0;
  unsigned char lo = 0x80, hi = 0xBF;  // allowed range of the second byte
  if (c >= 0xC2 && c <= 0xDF) {
    len = 2;
  } else if (c >= 0xE0 && c <= 0xEF) {
    len = 3;
    if (c == 0xE0) lo = 0xA0;
    if (c == 0xED) hi = 0x9F;
  } else if (c >= 0xF0 && c <= 0xF4) {
    len = 4;
    if (c == 0xF0) lo = 0x90;
    if (c == 0xF4) hi = 0x8F;
  } else {
    return 0;
  }
  if (i + len > s.size()) return 0;
  if (b(i + 1) < lo || b(i + 1) > hi) return 0;
  for (std::size_t k = 2; k < len; ++k)
    if (b(i + k) < 0x80 || b(i + k) > 0xBF) return 0;
  return len;
}

void check_is_text(const std::string& path, std::string_view text) {
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t len = text[i] == '\0' ? 0 : utf8_sequence_length(text, i);
    if (len == 0) {
      const Position p = position_of(text, i);
      throw InputError(path + ":" + std::to_string(p.line) + ": is not a text file (" +
                       (text[i] == '\0' ? "a NUL byte" : "bytes that are not UTF-8") + " at byte " + std::to_string(i) +
                       ").");
    }
    i += len;
  }
}

bool is_blank(std::string_view text) { return text.find_first_not_of(" \t\r\n") == std::string_view::npos; }

std::string describe_type(const nlohmann::json& v) {
  if (v.is_array()) return "a list";
  if (v.is_null()) return "nothing (null)";
  if (v.is_string()) return "a text";
  if (v.is_boolean()) return "a true/false value";
  if (v.is_number()) return "a number";
  return "a mapping";
}

void require_mapping(const Document& doc) {
  if (!doc.root.is_object())
    throw InputError(doc.where("") + ": the top level must be a mapping of keys to values, got " +
                     describe_type(doc.root) + ".");
}

std::string values_limit_message() {
  return "holds more than " + std::to_string(kMaxInputValues) +
         " values; a scene file is far smaller, so this looks like YAML aliases/anchors that "
         "expand without bound (an alias bomb).";
}

std::string depth_limit_message() {
  return "nests deeper than " + std::to_string(kMaxInputDepth) +
         " levels (deeply nested mappings or lists, or YAML aliases that refer to themselves).";
}

// ---------------------------------------------------------------------------------------------
// JSON

// Thrown from inside the parser callback to stop at a limit; caught around the parse.
struct JsonStop {
  std::string message;
};

// Follows the parser's events to know the JSON Pointer of the current value, so that the
// limits and duplicate keys (which nlohmann::json silently overwrites) can be reported.
class JsonWatcher {
 public:
  JsonWatcher(const Document& doc, std::vector<std::string>& errors) : doc_(doc), errors_(errors) {}

  bool on_event(nlohmann::json::parse_event_t event, const nlohmann::json& parsed) {
    using E = nlohmann::json::parse_event_t;
    switch (event) {
      case E::object_start:
      case E::array_start:
        count_value();
        if (frames_.size() + 1 > static_cast<std::size_t>(kMaxInputDepth))
          throw JsonStop{doc_.where(pointer()) + ": " + depth_limit_message()};
        frames_.push_back(Frame{event == E::array_start, 0, {}, {}});
        break;
      case E::key:
        on_key(parsed.get<std::string>());
        break;
      case E::object_end:
      case E::array_end:
        frames_.pop_back();
        value_done();
        break;
      case E::value:
        count_value();
        value_done();
        break;
    }
    return true;
  }

 private:
  struct Frame {
    bool is_array = false;
    std::size_t index = 0;  // array: index of the next element
    std::string key;        // object: key of the current member
    std::set<std::string> keys;
  };

  std::string pointer() const {
    std::string p;
    for (const auto& f : frames_) p = json_pointer_append(p, f.is_array ? std::to_string(f.index) : f.key);
    return p;
  }

  void count_value() {
    if (++values_ > kMaxInputValues)
      throw JsonStop{doc_.path + ": holds more than " + std::to_string(kMaxInputValues) +
                     " values; a scene file is far smaller."};
  }

  void on_key(const std::string& key) {
    Frame& f = frames_.back();
    f.key = key;
    if (!f.keys.insert(key).second)
      errors_.push_back(doc_.where(pointer()) + ": duplicate key '" + key + "' (each key may be given only once).");
  }

  void value_done() {
    if (!frames_.empty() && frames_.back().is_array) ++frames_.back().index;
  }

  const Document& doc_;
  std::vector<std::string>& errors_;
  std::vector<Frame> frames_;
  std::size_t values_ = 0;
};

// "[json.exception.parse_error.101] parse error at line 1, column 2: syntax error ..." ->
// "syntax error ..." (the position is reported separately, from the byte offset).
std::string json_error_text(const std::string& what) {
  std::string s = what;
  if (!s.empty() && s[0] == '[') {
    const auto close = s.find("] ");
    if (close != std::string::npos) s = s.substr(close + 2);
  }
  const auto column = s.find("column ");
  if (column != std::string::npos) {
    const auto colon = s.find(": ", column);
    if (colon != std::string::npos) s = s.substr(colon + 2);
  }
  return s;
}

Document parse_json(const std::string& path, const std::string& text) {
  Document doc;
  doc.path = path;
  doc.is_yaml = false;
  std::vector<std::string> errors;
  JsonWatcher watcher(doc, errors);
  try {
    doc.root = nlohmann::json::parse(text, [&](int, nlohmann::json::parse_event_t e, nlohmann::json& parsed) {
      return watcher.on_event(e, parsed);
    });
  } catch (const JsonStop& stop) {
    throw InputError(stop.message);
  } catch (const nlohmann::json::parse_error& e) {
    // e.byte counts from 1 and may point one past the end for "unexpected end of input".
    const std::size_t byte = e.byte == 0 ? 0 : e.byte - 1;
    const Position p = position_of(text, byte);
    throw InputError(path + ":" + std::to_string(p.line) + ": invalid JSON at byte " + std::to_string(e.byte) +
                     " (line " + std::to_string(p.line) + ", column " + std::to_string(p.column) +
                     "): " + sentence(json_error_text(e.what())));
  } catch (const nlohmann::json::exception& e) {
    // e.g. out_of_range.406 "number overflow parsing '1e999'"
    throw InputError(path + ": invalid JSON: " + sentence(json_error_text(e.what())));
  }
  if (!errors.empty()) throw InputError(errors);
  return doc;
}

// ---------------------------------------------------------------------------------------------
// YAML scalars. Typed by the YAML 1.2 core schema (so "yes"/"on" stay text), restricted to
// decimal numbers; the solver's validation rejects non-finite numbers with a clear message.

bool is_one_of(std::string_view s, std::initializer_list<std::string_view> options) {
  return std::find(options.begin(), options.end(), s) != options.end();
}

// [-+]? ( \.[0-9]+ | [0-9]+ ( \.[0-9]* )? ) ( [eE] [-+]? [0-9]+ )?
bool is_decimal_number(std::string_view s) {
  std::size_t i = 0;
  const auto digits = [&] {
    const std::size_t start = i;
    while (i < s.size() && s[i] >= '0' && s[i] <= '9') ++i;
    return i - start;
  };
  if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
  const std::size_t int_digits = digits();
  std::size_t frac_digits = 0;
  if (i < s.size() && s[i] == '.') {
    ++i;
    frac_digits = digits();
  }
  if (int_digits == 0 && frac_digits == 0) return false;
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
    if (digits() == 0) return false;
  }
  return i == s.size();
}

// A decimal number too large or too small for a double: decide which by the position of its
// leading digit, so that 1e999 becomes infinity (rejected later) and 1e-999 becomes zero.
double out_of_range_value(std::string_view s) {
  const bool negative = !s.empty() && s[0] == '-';
  const auto e = s.find_first_of("eE");
  const std::string_view mantissa = s.substr(0, e);
  long long exponent = 0;
  if (e != std::string_view::npos) {
    std::string_view ex = s.substr(e + 1);
    if (!ex.empty() && ex[0] == '+') ex.remove_prefix(1);
    // Saturate: from_chars leaves the value alone on overflow, so clamp by hand.
    if (std::from_chars(ex.data(), ex.data() + ex.size(), exponent).ec != std::errc())
      exponent = (!ex.empty() && ex[0] == '-') ? -1000000 : 1000000;
  }
  // Decimal magnitude of the leading non-zero digit.
  long long magnitude = 0;
  const auto point = mantissa.find('.');
  const auto first = mantissa.find_first_of("123456789");
  if (first == std::string_view::npos) return negative ? -0.0 : 0.0;
  if (point == std::string_view::npos || first < point)
    magnitude = static_cast<long long>((point == std::string_view::npos ? mantissa.size() : point) - first);
  else
    magnitude = -static_cast<long long>(first - point - 1);
  const bool huge = magnitude + exponent > 0;
  const double v = huge ? std::numeric_limits<double>::infinity() : 0.0;
  return negative ? -v : v;
}

std::optional<double> parse_number(std::string_view s) {
  if (is_one_of(s, {".inf", ".Inf", ".INF", "+.inf", "+.Inf", "+.INF"})) return std::numeric_limits<double>::infinity();
  if (is_one_of(s, {"-.inf", "-.Inf", "-.INF"})) return -std::numeric_limits<double>::infinity();
  if (is_one_of(s, {".nan", ".NaN", ".NAN"})) return std::numeric_limits<double>::quiet_NaN();
  if (!is_decimal_number(s)) return std::nullopt;
  std::string_view t = s;
  if (t[0] == '+') t.remove_prefix(1);  // from_chars takes no leading '+'
  double v = 0.0;
  const auto res = std::from_chars(t.data(), t.data() + t.size(), v);
  if (res.ec == std::errc::result_out_of_range) return out_of_range_value(s);
  if (res.ec != std::errc() || res.ptr != t.data() + t.size()) return std::nullopt;
  return v;
}

std::optional<bool> parse_bool(std::string_view s) {
  if (is_one_of(s, {"true", "True", "TRUE"})) return true;
  if (is_one_of(s, {"false", "False", "FALSE"})) return false;
  return std::nullopt;
}

bool is_null_text(std::string_view s) { return is_one_of(s, {"", "~", "null", "Null", "NULL"}); }

nlohmann::json plain_scalar(const std::string& s) {
  if (auto b = parse_bool(s)) return *b;
  if (is_null_text(s)) return nullptr;
  if (auto d = parse_number(s)) return *d;
  return s;
}

constexpr std::string_view kCoreTag = "tag:yaml.org,2002:";

// The value of a scalar with its tag; nullopt with `problem` set when the tag does not fit.
std::optional<nlohmann::json> typed_scalar(const std::string& tag, const std::string& s, std::string& problem) {
  if (tag == "?") return plain_scalar(s);
  if (tag == "!" || tag == std::string(kCoreTag) + "str") return nlohmann::json(s);
  if (tag == std::string(kCoreTag) + "bool") {
    if (auto b = parse_bool(s)) return nlohmann::json(*b);
  } else if (tag == std::string(kCoreTag) + "float" || tag == std::string(kCoreTag) + "int") {
    if (auto d = parse_number(s)) return nlohmann::json(*d);
  } else if (tag == std::string(kCoreTag) + "null") {
    if (is_null_text(s)) return nlohmann::json(nullptr);
  } else {
    problem = "the YAML tag '" + tag + "' is not supported (use plain or quoted values).";
    return std::nullopt;
  }
  problem = "'" + s + "' does not fit its tag '" + tag + "'.";
  return std::nullopt;
}

// ---------------------------------------------------------------------------------------------
// YAML nodes -> JSON. yaml-cpp shares the node of an anchor among all its aliases, so the graph
// it returns is small even for an alias bomb, but expanding it is not: count what we build and
// how deep we are, and stop at the limits.

class YamlConverter {
 public:
  explicit YamlConverter(Document& doc) : doc_(doc) {}

  void convert_root(const YAML::Node& root) {
    record_line("", root.Mark());
    doc_.root = convert(root, "", 0);
    if (!errors_.empty()) throw InputError(errors_);
  }

 private:
  std::string at(const YAML::Mark& mark) const {
    return mark.is_null() ? doc_.path : doc_.path + ":" + std::to_string(mark.line + 1);
  }

  void record_line(const std::string& pointer, const YAML::Mark& mark) {
    if (!mark.is_null()) doc_.line_of.emplace(pointer, mark.line + 1);
  }

  nlohmann::json convert(const YAML::Node& node, const std::string& pointer, int depth) {
    if (++values_ > kMaxInputValues) throw InputError(at(node.Mark()) + ": " + values_limit_message());
    if (depth > kMaxInputDepth) throw InputError(at(node.Mark()) + ": " + depth_limit_message());
    switch (node.Type()) {
      case YAML::NodeType::Scalar:
        return scalar(node);
      case YAML::NodeType::Sequence:
        return sequence(node, pointer, depth);
      case YAML::NodeType::Map:
        return mapping(node, pointer, depth);
      case YAML::NodeType::Null:
      case YAML::NodeType::Undefined:
        break;
    }
    return nullptr;
  }

  nlohmann::json scalar(const YAML::Node& node) {
    std::string problem;
    if (auto v = typed_scalar(node.Tag(), node.Scalar(), problem)) return *v;
    errors_.push_back(at(node.Mark()) + ": " + problem);
    return nullptr;
  }

  nlohmann::json sequence(const YAML::Node& node, const std::string& pointer, int depth) {
    nlohmann::json out = nlohmann::json::array();
    std::size_t i = 0;
    for (const auto& element : node) {
      const std::string child = json_pointer_append(pointer, std::to_string(i++));
      record_line(child, element.Mark());
      out.push_back(convert(element, child, depth + 1));
    }
    return out;
  }

  nlohmann::json mapping(const YAML::Node& node, const std::string& pointer, int depth) {
    nlohmann::json out = nlohmann::json::object();
    std::map<std::string, int> first_line;  // yaml-cpp keeps duplicate keys: find them here
    for (const auto& entry : node) {
      const YAML::Node& key = entry.first;
      if (!key.IsScalar()) {
        errors_.push_back(at(key.Mark()) + ": a key must be a plain name, not " +
                          (key.IsNull() ? "empty" : "a list or mapping") + ".");
        continue;
      }
      const std::string name = key.Scalar();
      if (name == "<<" && key.Tag() == "?") {
        errors_.push_back(at(key.Mark()) + ": YAML merge keys ('<<') are not supported.");
        continue;
      }
      const int line = key.Mark().is_null() ? 0 : key.Mark().line + 1;
      if (auto [it, fresh] = first_line.emplace(name, line); !fresh) {
        errors_.push_back(at(key.Mark()) + ": duplicate key '" + name + "' (first given on line " +
                          std::to_string(it->second) + ").");
        continue;
      }
      const std::string child = json_pointer_append(pointer, name);
      record_line(child, key.Mark());  // the key's line: an empty or block value starts later
      out[name] = convert(entry.second, child, depth + 1);
    }
    return out;
  }

  Document& doc_;
  std::vector<std::string> errors_;
  std::size_t values_ = 0;
};

std::string yaml_error_text(const YAML::Exception& e) {
  // DeepRecursion reports itself as "bad file"; say what happened instead.
  if (dynamic_cast<const YAML::DeepRecursion*>(&e)) return depth_limit_message();
  return "invalid YAML: " + sentence(e.msg);
}

// Parses without building anything: used only to count documents.
class IgnoreEvents : public YAML::EventHandler {
 public:
  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t, const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
};

// Runs a yaml-cpp call, turning its exceptions into an InputError at the line they name.
template <class F>
auto yaml_call(const std::string& path, F&& f) {
  try {
    return f();
  } catch (const YAML::Exception& e) {
    const std::string where = e.mark.is_null() ? path : path + ":" + std::to_string(e.mark.line + 1);
    throw InputError(where + ": " + yaml_error_text(e));
  }
}

// How many documents TEXT holds, counting no further than 2. Not YAML::LoadAll: in yaml-cpp
// 0.7 it loops forever (allocating without bound) on a stray ',' at top level, because the
// parser then yields empty documents without consuming anything. Stopping at 2 bounds it.
int count_documents(const std::string& path, const std::string& text) {
  return yaml_call(path, [&] {
    std::istringstream in(text);
    YAML::Parser parser(in);
    IgnoreEvents ignore;
    int n = 0;
    while (n < 2 && parser.HandleNextDocument(ignore)) ++n;
    return n;
  });
}

Document parse_yaml(const std::string& path, const std::string& text) {
  Document doc;
  doc.path = path;
  doc.is_yaml = true;
  const YAML::Node first = yaml_call(path, [&] { return YAML::Load(text); });
  // Counted after the first document loaded, so that its errors are the ones reported.
  const int documents = count_documents(path, text);
  if (documents == 0) throw InputError(path + ": is empty (no YAML document in it).");
  YamlConverter(doc).convert_root(first);
  require_mapping(doc);
  if (documents > 1)
    throw InputError(path +
                     ": holds more than one YAML document (separated by '---'), or text "
                     "after the end of the first; an input file holds exactly one.");
  return doc;
}

Document load(const std::string& path) {
  const std::string text = read_bounded(path);
  if (is_blank(text)) throw InputError(path + ": is empty.");
  check_is_text(path, text);
  Document doc = ends_with_json(path) ? parse_json(path, text) : parse_yaml(path, text);
  require_mapping(doc);
  return doc;
}

}  // namespace

InputError::InputError(std::vector<std::string> messages)
    : std::runtime_error(join_lines(messages)), messages_(std::move(messages)) {}

std::string json_pointer_append(const std::string& pointer, const std::string& segment) {
  std::string out = pointer + "/";
  for (char c : segment) {
    if (c == '~')
      out += "~0";
    else if (c == '/')
      out += "~1";
    else
      out += c;
  }
  return out;
}

int Document::line(const std::string& pointer) const {
  if (!is_yaml) return 0;
  // Walk up to the nearest ancestor with a known line ("/a/b" -> "/a" -> "").
  std::string p = pointer;
  while (true) {
    if (auto it = line_of.find(p); it != line_of.end()) return it->second;
    if (p.empty()) return 0;
    const auto slash = p.rfind('/');
    p.erase(slash == std::string::npos ? 0 : slash);
  }
}

std::string Document::where(const std::string& pointer) const {
  if (!is_yaml) return pointer.empty() ? path : path + " at JSON Pointer " + pointer;
  const int n = line(pointer);
  return n > 0 ? path + ":" + std::to_string(n) : path;
}

Document load_document(const std::string& path) {
  try {
    return load(path);
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    // Nothing else is expected; should a library still throw (e.g. out of memory), the caller
    // gets the one exception type it handles, naming the file.
    throw InputError(path + ": cannot be loaded (" + std::string(e.what()) + ").");
  }
}

}  // namespace fracsph::campaign
