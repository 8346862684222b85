#include "campaign/scene_file.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <optional>
#include <set>

#include "solver/scene.hpp"

namespace fracsph::campaign {

namespace {

// Messages are sentences: end them with a full stop unless they already end in punctuation.
std::string sentence(std::string s) {
  if (s.empty() || (s.back() != '.' && s.back() != '?' && s.back() != '!')) s += '.';
  return s;
}

std::string join(const std::vector<std::string>& items, const std::string& sep) {
  std::string s;
  for (std::size_t i = 0; i < items.size(); ++i) s += (i ? sep : "") + items[i];
  return s;
}

std::string known_scenes() {
  const auto names = public_scene_names();
  return names.empty() ? "(none registered)" : join(names, ", ");
}

// Problems found in a file, each remembered with its line so that they can be reported in
// the order of the file rather than the order of the checks.
class Problems {
 public:
  explicit Problems(const Document& doc) : doc_(doc) {}

  // TEXT follows the location of POINTER: "scene.yaml:4: <text>."
  void add(const std::string& pointer, const std::string& text) {
    items_.push_back({doc_.line(pointer), sentence(doc_.where(pointer) + ": " + text)});
  }
  [[nodiscard]] bool empty() const { return items_.empty(); }

  [[nodiscard]] std::vector<std::string> in_file_order() const {
    auto sorted = items_;
    std::stable_sort(sorted.begin(), sorted.end(), [](const Item& a, const Item& b) { return a.line < b.line; });
    std::vector<std::string> out;
    for (auto& item : sorted) out.push_back(std::move(item.text));
    return out;
  }

 private:
  struct Item {
    int line;  // 0 for JSON: keeps the order of the checks
    std::string text;
  };
  const Document& doc_;
  std::vector<Item> items_;
};

// The file's keys as the solver sees them: dotted keys with single values, plus where each
// one was written (so that errors point at the key even when it was written "fluid.s_ff: 1").
struct Flattened {
  std::map<std::string, solver::ParamValue> values;
  std::map<std::string, std::string> pointer_of;
  std::set<std::string> bad_keys;  // reported here already; the solver need not repeat them
};

class Flattener {
 public:
  Flattener(const Document& doc, Flattened& out, Problems& problems) : doc_(doc), out_(out), problems_(problems) {}

  void add(const nlohmann::json& v, const std::string& key, const std::string& pointer) {
    if (v.is_object()) {
      for (const auto& [name, child] : v.items()) add(child, key + "." + name, json_pointer_append(pointer, name));
      return;
    }
    if (v.is_array() || v.is_null() || v.is_binary() || v.is_discarded()) {
      fail(key, pointer,
           std::string("expected a single value (a number, true/false or a text), got ") +
               (v.is_array() ? "a list" : "nothing (null)"));
      return;
    }
    if (auto it = out_.pointer_of.find(key); it != out_.pointer_of.end()) {
      fail(key, pointer, "given twice (also at " + doc_.where(it->second) + ")");
      return;
    }
    out_.pointer_of[key] = pointer;
    out_.values[key] = leaf_value(v);
  }

 private:
  static solver::ParamValue leaf_value(const nlohmann::json& v) {
    if (v.is_boolean()) return v.get<bool>();
    if (v.is_string()) return v.get<std::string>();
    return v.get<double>();  // integers too: the solver checks integrality itself
  }

  void fail(const std::string& key, const std::string& pointer, const std::string& what) {
    out_.bad_keys.insert(key);
    problems_.add(pointer, "key '" + key + "': " + what);
  }

  const Document& doc_;
  Flattened& out_;
  Problems& problems_;
};

// The scene name, or "" after recording why there is none.
std::string scene_name(const Document& doc, Problems& problems) {
  const auto it = doc.root.find("scene");
  if (it == doc.root.end()) {
    problems.add("", "missing required key 'scene' (one of " + known_scenes() + ")");
    return {};
  }
  if (!it->is_string() || it->get<std::string>().empty()) {
    problems.add("/scene", "key 'scene': expected the name of a scene (one of " + known_scenes() + ")");
    return {};
  }
  return it->get<std::string>();
}

// The scene's declarations, or nullopt after recording that the scene is unknown.
std::optional<std::vector<solver::ParamDecl>> declarations(const std::string& scene, Problems& problems) {
  try {
    return solver::scene_parameters(scene);
  } catch (const solver::InvalidParameters&) {
    problems.add("/scene", "key 'scene': unknown scene '" + scene + "'" + did_you_mean(public_scene_names(), scene) +
                               "; known scenes: " + known_scenes());
    return std::nullopt;
  }
}

// Optimal string alignment distance: insertions, deletions, substitutions and transpositions of
// neighbours ("grdi" -> "grid" is one edit) each count 1.
std::size_t edit_distance(const std::string& a, const std::string& b) {
  const std::size_t m = a.size(), n = b.size();
  std::vector<std::vector<std::size_t>> d(m + 1, std::vector<std::size_t>(n + 1));
  for (std::size_t i = 0; i <= m; ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= n; ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= m; ++i)
    for (std::size_t j = 1; j <= n; ++j) {
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return d[m][n];
}

// For a misspelt key, the declared key it most likely meant ("" if none is close).
std::string closest_key(const std::vector<solver::ParamDecl>& decls, const std::string& key) {
  std::vector<std::string> keys;
  for (const auto& d : decls) keys.push_back(d.key);
  return closest_name(keys, key);
}

void validate(const std::vector<solver::ParamDecl>& decls, const Flattened& flat, Problems& problems) {
  solver::Params resolved;
  for (const auto& e : solver::resolve_params(decls, flat.values, resolved)) {
    if (flat.bad_keys.count(e.key)) continue;  // e.g. "missing" for a key given as a list
    const auto it = flat.pointer_of.find(e.key);
    const std::string pointer = it != flat.pointer_of.end() ? it->second : json_pointer_of_key(e.key);
    std::string msg = "key '" + e.key + "': " + e.message;
    if (flat.values.count(e.key) && !solver::find_decl(decls, e.key)) {
      if (const std::string guess = closest_key(decls, e.key); !guess.empty())
        msg += " (did you mean '" + guess + "'?)";
    }
    problems.add(pointer, msg);
  }
}

}  // namespace

std::vector<std::string> public_scene_names() {
  std::vector<std::string> names;
  for (auto& n : solver::scene_names())
    if (n.rfind("test_", 0) != 0) names.push_back(std::move(n));
  return names;
}

std::string closest_name(const std::vector<std::string>& candidates, const std::string& name) {
  // Two edits for a name of 4 or more characters ("grdi" -> "grid"), one for shorter ones.
  const std::size_t tolerance = name.size() < 4 ? 1 : std::max<std::size_t>(2, name.size() / 5);
  std::string best;
  std::size_t best_distance = tolerance + 1;
  for (const auto& c : candidates) {
    const std::size_t dist = edit_distance(c, name);
    if (dist < best_distance && dist > 0) {
      best = c;
      best_distance = dist;
    }
  }
  return best;
}

std::string did_you_mean(const std::vector<std::string>& candidates, const std::string& name) {
  const std::string guess = closest_name(candidates, name);
  return guess.empty() ? "" : " (did you mean '" + guess + "'?)";
}

std::optional<std::string> end_time_before_setup(const std::string& scene, const solver::Params& resolved) {
  const solver::Scene* sc = solver::find_scene(scene);
  if (!sc || !resolved.has("stop.end_time")) return std::nullopt;
  const double setup = sc->energy_conserved_from(resolved);
  const double end = resolved.real("stop.end_time");
  if (!std::isfinite(setup) || setup <= 0.0 || end > setup) return std::nullopt;
  std::string keys;
  for (const char* k : {"relax.time", "ramp.gravity_time", "ramp.s_fs_time", "settle.window", "settle.max_time"})
    if (resolved.has(k))
      keys += (keys.empty() ? "" : ", ") + std::string(k) + " = " + solver::format_number(resolved.real(k));
  return "key 'stop.end_time': " + solver::format_number(end) +
         " ends the run before its set-up is over (at t = " + solver::format_number(setup) + " from " + keys +
         "), so nothing would be measured after the set-up; give stop.end_time above " + solver::format_number(setup) +
         " or a shorter set-up";
}

std::string json_pointer_of_key(const std::string& dotted_key) {
  std::string pointer;
  std::size_t start = 0;
  while (true) {
    const auto dot = dotted_key.find('.', start);
    pointer = json_pointer_append(pointer, dotted_key.substr(start, dot - start));
    if (dot == std::string::npos) return pointer;
    start = dot + 1;
  }
}

solver::SceneSpec scene_spec_from_document(const Document& doc, const std::vector<std::string>& ignore_top_level) {
  if (!doc.root.is_object()) throw InputError(doc.where("") + ": the top level must be a mapping of keys to values.");
  Problems problems(doc);
  const std::string scene = scene_name(doc, problems);

  Flattened flat;
  Flattener flattener(doc, flat, problems);
  for (const auto& [name, value] : doc.root.items()) {
    if (name == "scene") continue;
    if (std::find(ignore_top_level.begin(), ignore_top_level.end(), name) != ignore_top_level.end()) continue;
    flattener.add(value, name, json_pointer_append("", name));
  }
  if (!scene.empty()) {
    if (const auto decls = declarations(scene, problems)) validate(*decls, flat, problems);
  }
  if (!problems.empty()) throw InputError(problems.in_file_order());
  return solver::SceneSpec{scene, flat.values};
}

void resolve_file_paths(const std::string& scene, std::map<std::string, solver::ParamValue>& values,
                        const std::string& document_path) {
  if (document_path.empty() || !solver::find_scene(scene)) return;
  const std::filesystem::path dir = std::filesystem::path(document_path).parent_path();
  for (const auto& d : solver::scene_parameters(scene)) {
    if (d.type != solver::ParamType::File) continue;
    const auto it = values.find(d.key);
    if (it == values.end() || !std::holds_alternative<std::string>(it->second)) continue;
    const std::string& v = std::get<std::string>(it->second);
    if (!v.empty() && std::filesystem::path(v).is_relative())
      it->second = std::filesystem::absolute(dir / v).lexically_normal().string();
  }
}

solver::SceneSpec load_scene_file(const std::string& path) {
  solver::SceneSpec spec = scene_spec_from_document(load_document(path));
  resolve_file_paths(spec.scene, spec.values, path);
  return spec;
}

}  // namespace fracsph::campaign
