#include "campaign/study.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>
#include <unordered_map>

#include "campaign/job_id.hpp"
#include "campaign/scene_file.hpp"

namespace fracsph::campaign {

namespace {

const std::vector<std::string> kStudyKeys = {"study", "grid", "fit", "exclude", "series_points"};
constexpr std::size_t kMaxReportedJobErrors = 5;

std::string sentence(std::string s) {
  if (s.empty() || (s.back() != '.' && s.back() != '?' && s.back() != '!')) s += '.';
  return s;
}

std::string describe(const nlohmann::json& v) {
  if (v.is_null()) return "nothing (null)";
  if (v.is_array()) return "a list";
  if (v.is_object()) return "a mapping";
  if (v.is_boolean()) return v.get<bool>() ? "true" : "false";
  if (v.is_string()) return "the text '" + v.get<std::string>().substr(0, 60) + "'";
  if (v.is_number()) return "the number " + solver::format_number(v.get<double>());
  return "an unsupported value";
}

std::string value_text(const solver::ParamValue& v) {
  if (std::holds_alternative<double>(v)) return solver::format_number(std::get<double>(v));
  if (std::holds_alternative<bool>(v)) return std::get<bool>(v) ? "true" : "false";
  return std::get<std::string>(v);
}

class Checker {
 public:
  Checker(const Document& doc, const StudyOptions& opt) : doc_(doc), opt_(opt) {}

  void add(const std::string& pointer, const std::string& text) {
    items_.push_back({doc_.line(pointer), sentence(doc_.where(pointer) + ": " + text)});
  }
  void add_raw(std::string text) { items_.push_back({0, std::move(text)}); }
  [[nodiscard]] bool empty() const { return items_.empty(); }
  [[noreturn]] void raise() const {
    auto sorted = items_;
    std::stable_sort(sorted.begin(), sorted.end(), [](const Item& a, const Item& b) { return a.line < b.line; });
    std::vector<std::string> out;
    for (auto& i : sorted) out.push_back(std::move(i.text));
    throw InputError(out);
  }

  const Document& doc() const { return doc_; }
  const StudyOptions& options() const { return opt_; }

 private:
  struct Item {
    int line;
    std::string text;
  };
  const Document& doc_;
  const StudyOptions& opt_;
  std::vector<Item> items_;
};

// A finite number from a node, or an error.
bool number_of(Checker& c, const nlohmann::json& v, const std::string& pointer, const std::string& what, double& out) {
  if (!v.is_number()) {
    c.add(pointer, what + ": expected a number, got " + describe(v));
    return false;
  }
  out = v.get<double>();
  if (!std::isfinite(out)) {
    c.add(pointer, what + ": expected a finite number, got " + solver::format_number(out));
    return false;
  }
  return true;
}

// A range {from, to, count} or {from, to, step}: the values, or false after reporting.
bool expand_range(Checker& c, const nlohmann::json& r, const std::string& key, const std::string& pointer,
                  std::vector<double>& out) {
  const std::string what = "grid axis '" + key + "'";
  bool ok = true;
  for (const auto& [k, v] : r.items()) {
    (void)v;
    if (k != "from" && k != "to" && k != "count" && k != "step") {
      c.add(json_pointer_append(pointer, k),
            what + ": unknown range key '" + k + "' (a range is {from, to, count} or {from, to, step})");
      ok = false;
    }
  }
  for (const char* need : {"from", "to"}) {
    if (!r.contains(need)) {
      c.add(pointer, what + ": a range needs '" + std::string(need) + "' ({from, to, count} or {from, to, step})");
      ok = false;
    }
  }
  const bool has_count = r.contains("count"), has_step = r.contains("step");
  if (has_count == has_step) {
    c.add(pointer, what + ": a range needs exactly one of 'count' or 'step'");
    ok = false;
  }
  if (!ok) return false;
  double from = 0, to = 0;
  if (!number_of(c, r["from"], json_pointer_append(pointer, "from"), what + " 'from'", from)) ok = false;
  if (!number_of(c, r["to"], json_pointer_append(pointer, "to"), what + " 'to'", to)) ok = false;
  if (!ok) return false;
  if (has_count) {
    double count = 0;
    const std::string cp = json_pointer_append(pointer, "count");
    if (!number_of(c, r["count"], cp, what + " 'count'", count)) return false;
    if (count != std::floor(count) || count < 1 || count > static_cast<double>(kMaxAxisValues)) {
      c.add(cp, what + " 'count': expected a whole number in [1, " + std::to_string(kMaxAxisValues) + "], got " +
                    solver::format_number(count));
      return false;
    }
    const auto n = static_cast<std::size_t>(count);
    if (n == 1 && from != to) {
      c.add(cp, what + ": count 1 needs from == to");
      return false;
    }
    for (std::size_t i = 0; i < n; ++i)
      out.push_back(i + 1 == n ? to : from + (to - from) * static_cast<double>(i) / static_cast<double>(n - 1));
    return true;
  }
  double step = 0;
  const std::string sp = json_pointer_append(pointer, "step");
  if (!number_of(c, r["step"], sp, what + " 'step'", step)) return false;
  if (step == 0 || (to - from) / step < 0) {
    c.add(sp, what + " 'step': expected a number that leads from " + solver::format_number(from) + " to " +
                  solver::format_number(to) + ", got " + solver::format_number(step));
    return false;
  }
  const double span = (to - from) / step;
  if (!std::isfinite(span) || span + 1 > static_cast<double>(kMaxAxisValues)) {
    c.add(sp, what + ": the range has more than " + std::to_string(kMaxAxisValues) + " values");
    return false;
  }
  const auto n = static_cast<std::size_t>(std::floor(span * (1 + 1e-12) + 1e-9)) + 1;
  for (std::size_t i = 0; i < n; ++i) out.push_back(from + step * static_cast<double>(i));
  return true;
}

// Values of one axis (a list or a range), canonical; false after reporting.
bool axis_values(Checker& c, const std::vector<solver::ParamDecl>* decls, const std::string& key,
                 const nlohmann::json& v, const std::string& pointer, GridAxis& axis) {
  axis.key = key;
  axis.pointer = pointer;
  const std::string what = "grid axis '" + key + "'";
  if (decls && !solver::find_decl(*decls, key)) {
    std::string known;
    for (const auto& d : *decls) known += (known.empty() ? "" : ", ") + d.key;
    c.add(pointer, what + ": not a key of the scene (keys: " + known + ")");
    return false;
  }
  if (v.is_array()) {
    if (v.empty()) {
      c.add(pointer, what + ": empty axis (give at least one value)");
      return false;
    }
    if (v.size() > kMaxAxisValues) {
      c.add(pointer, what + ": more than " + std::to_string(kMaxAxisValues) + " values");
      return false;
    }
    bool ok = true;
    for (std::size_t i = 0; i < v.size(); ++i) {
      const auto& e = v[i];
      const std::string p = json_pointer_append(pointer, std::to_string(i));
      if (e.is_number()) {
        const double x = e.get<double>();
        if (!std::isfinite(x)) {
          c.add(p, what + ": expected a finite number, got " + solver::format_number(x));
          ok = false;
          continue;
        }
        axis.values.push_back(canonical_number(x));
      } else if (e.is_boolean()) {
        axis.values.push_back(e.get<bool>());
      } else if (e.is_string()) {
        axis.values.push_back(e.get<std::string>());
      } else {
        c.add(p, what + ": expected a single value (a number, true/false or a text), got " + describe(e));
        ok = false;
        continue;
      }
      axis.value_pointers.push_back(p);
    }
    if (!ok) return false;
  } else if (v.is_object()) {
    std::vector<double> xs;
    if (!expand_range(c, v, key, pointer, xs)) return false;
    for (double x : xs) {
      axis.values.push_back(canonical_number(x));
      axis.value_pointers.push_back(pointer);
    }
  } else {
    c.add(pointer, what + ": expected a list of values or a range {from, to, count} / {from, to, step}, got " +
                       describe(v));
    return false;
  }
  // Duplicates within an axis (after canonicalisation: 30.000000000000004 is 30).
  std::map<std::string, std::size_t> seen;
  for (std::size_t i = 0; i < axis.values.size(); ++i) {
    const std::string t = canonical_value_text(axis.values[i]);
    auto [it, inserted] = seen.emplace(t, i);
    if (!inserted) {
      c.add(axis.value_pointers[i], what + ": duplicate value " + value_text(axis.values[i]) + " (also value #" +
                                        std::to_string(it->second + 1) + ")");
      return false;
    }
  }
  return true;
}

void parse_grid(Checker& c, const nlohmann::json& grid, const std::vector<solver::ParamDecl>* decls,
                const solver::SceneSpec& base, Study& study) {
  if (!grid.is_object()) {
    c.add("/grid", "key 'grid': expected a mapping of scene keys to values or ranges, got " + describe(grid));
    return;
  }
  if (grid.empty()) {
    c.add("/grid", "key 'grid': empty grid (give at least one axis)");
    return;
  }
  std::set<std::string> axis_keys;
  auto add_axis = [&](const std::string& key, const nlohmann::json& v, const std::string& pointer, GridFactor& f) {
    if (key == "scene") {
      c.add(pointer, "grid axis 'scene': the scene cannot vary within a study");
      return false;
    }
    if (!axis_keys.insert(key).second) {
      c.add(pointer, "grid axis '" + key + "': given twice in the grid");
      return false;
    }
    if (base.values.count(key)) {
      c.add(pointer, "grid axis '" + key + "': also given as a scene value (at " +
                         c.doc().where(json_pointer_of_key(key)) + "); give it in one place only");
      return false;
    }
    GridAxis axis;
    if (!axis_values(c, decls, key, v, pointer, axis)) return false;
    f.axes.push_back(std::move(axis));
    return true;
  };
  for (const auto& [key, v] : grid.items()) {
    const std::string pointer = json_pointer_append("/grid", key);
    if (key != "zip") {
      GridFactor f;
      if (add_axis(key, v, pointer, f)) study.factors.push_back(std::move(f));
      continue;
    }
    // zip: a mapping of axes, or a list of mappings, all merged into one group of equal length.
    GridFactor f;
    std::vector<std::pair<const nlohmann::json*, std::string>> groups;
    if (v.is_object()) {
      groups.emplace_back(&v, pointer);
    } else if (v.is_array() && !v.empty()) {
      for (std::size_t i = 0; i < v.size(); ++i) {
        const std::string p = json_pointer_append(pointer, std::to_string(i));
        if (!v[i].is_object()) c.add(p, "grid 'zip': expected a mapping of axis to values, got " + describe(v[i]));
        else groups.emplace_back(&v[i], p);
      }
    } else {
      c.add(pointer, "grid 'zip': expected a list of {axis: values} mappings, got " + describe(v));
      continue;
    }
    bool ok = true;
    for (const auto& [g, gp] : groups)
      for (const auto& [k, vals] : g->items()) ok = add_axis(k, vals, json_pointer_append(gp, k), f) && ok;
    if (!ok) continue;
    if (f.axes.empty()) {
      c.add(pointer, "grid 'zip': empty (give at least one axis)");
      continue;
    }
    for (const auto& a : f.axes) {
      if (a.values.size() != f.axes.front().values.size()) {
        c.add(a.pointer, "grid 'zip': axis '" + a.key + "' has " + std::to_string(a.values.size()) +
                             " values but '" + f.axes.front().key + "' has " +
                             std::to_string(f.axes.front().values.size()) + "; zipped axes need equal lengths");
        ok = false;
      }
    }
    if (ok) study.factors.push_back(std::move(f));
  }
}

void expand(Checker& c, const std::vector<solver::ParamDecl>& decls, Study& study) {
  std::size_t total = 1;
  for (const auto& f : study.factors) {
    if (f.size() == 0) return;
    if (total > kHardMaxJobs / f.size()) {
      total = kHardMaxJobs + 1;
      break;
    }
    total *= f.size();
  }
  if (total > kHardMaxJobs) {
    c.add("/grid", "key 'grid': more than " + std::to_string(kHardMaxJobs) + " jobs; split the study");
    return;
  }
  if (total > c.options().max_jobs && !c.options().allow_large) {
    c.add("/grid", "key 'grid': " + std::to_string(total) + " jobs, above the limit of " +
                       std::to_string(c.options().max_jobs) + "; pass --allow-large to run it anyway");
    return;
  }
  std::unordered_map<std::string, std::size_t> seen;
  std::size_t reported = 0;
  std::vector<std::size_t> idx(study.factors.size(), 0);
  study.jobs.reserve(total);
  for (std::size_t n = 0; n < total; ++n) {
    // Mixed radix, the first factor slowest.
    std::size_t rest = n;
    for (std::size_t f = study.factors.size(); f-- > 0;) {
      idx[f] = rest % study.factors[f].size();
      rest /= study.factors[f].size();
    }
    JobSpec job;
    job.seq = n;
    job.spec.scene = study.base.scene;
    job.spec.values = study.base.values;
    std::string point;
    std::map<std::string, std::string> pointer_of;
    for (std::size_t f = 0; f < study.factors.size(); ++f)
      for (const auto& a : study.factors[f].axes) {
        job.spec.values[a.key] = a.values[idx[f]];
        pointer_of[a.key] = a.value_pointers[idx[f]];
        point += (point.empty() ? "" : ", ") + a.key + "=" + value_text(a.values[idx[f]]);
      }
    solver::Params resolved;
    const auto errors = solver::resolve_params(decls, job.spec.values, resolved);
    if (!errors.empty()) {
      for (const auto& e : errors) {
        if (reported >= kMaxReportedJobErrors) break;
        auto it = pointer_of.find(e.key);
        const std::string where = it != pointer_of.end() ? it->second : json_pointer_of_key(e.key);
        c.add(where, "job #" + std::to_string(n + 1) + " (" + point + "): key '" + e.key + "': " + e.message);
        ++reported;
      }
      if (reported >= kMaxReportedJobErrors) {
        c.add_raw(c.doc().path + ": (further jobs not checked after " + std::to_string(kMaxReportedJobErrors) +
                  " errors)");
        return;
      }
      continue;
    }
    job.id = job_id(job.spec.scene, job.spec.values);
    auto [it, inserted] = seen.emplace(job.id, n);
    if (!inserted) {
      if (reported++ < kMaxReportedJobErrors)
        c.add("/grid", "key 'grid': job #" + std::to_string(n + 1) + " (" + point + ") is the same point as job #" +
                           std::to_string(it->second + 1) + " (duplicate point)");
      continue;
    }
    study.jobs.push_back(std::move(job));
  }
}

}  // namespace

bool is_safe_study_name(const std::string& name) {
  if (name.empty() || name.size() > 100 || name[0] == '.' || name[0] == '-') return false;
  return std::all_of(name.begin(), name.end(), [](char ch) {
    return (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9') || ch == '_' ||
           ch == '.' || ch == '-';
  });
}

nlohmann::json values_to_json(const std::map<std::string, solver::ParamValue>& values) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [k, v] : values) {
    if (std::holds_alternative<double>(v)) j[k] = std::get<double>(v);
    else if (std::holds_alternative<bool>(v)) j[k] = std::get<bool>(v);
    else j[k] = std::get<std::string>(v);
  }
  return j;
}

std::map<std::string, solver::ParamValue> values_from_json(const nlohmann::json& j) {
  std::map<std::string, solver::ParamValue> out;
  for (const auto& [k, v] : j.items()) {
    if (v.is_boolean()) out[k] = v.get<bool>();
    else if (v.is_string()) out[k] = v.get<std::string>();
    else if (v.is_number()) out[k] = v.get<double>();
  }
  return out;
}

Study study_from_document(const Document& doc, std::string text, const StudyOptions& options) {
  Checker c(doc, options);
  Study study;
  study.path = doc.path;
  study.text = std::move(text);
  study.text_hash = sha256_hex(study.text);
  const auto& root = doc.root;
  if (!root.is_object()) throw InputError(doc.where("") + ": the top level must be a mapping of keys to values.");

  // study: NAME
  if (auto it = root.find("study"); it == root.end()) {
    c.add("", "missing required key 'study' (the study's name: letters, digits, '_', '.', '-')");
  } else if (!it->is_string() || !is_safe_study_name(it->get<std::string>())) {
    c.add("/study", "key 'study': expected a name of 1 to 100 characters from A-Z a-z 0-9 _ . - not starting with "
                    "'.' or '-' (no path separators), got " + describe(*it));
  } else {
    study.name = it->get<std::string>();
  }
  if (auto it = root.find("series_points"); it != root.end()) {
    if (!it->is_number() || !std::isfinite(it->get<double>()) || it->get<double>() != std::floor(it->get<double>()) ||
        it->get<double>() < 2 || it->get<double>() > 100000)
      c.add("/series_points", "key 'series_points': expected a whole number in [2, 100000], got " + describe(*it));
    else
      study.series_points = static_cast<int>(it->get<double>());
  }
  for (const char* k : {"fit", "exclude"}) {
    if (auto it = root.find(k); it != root.end()) {
      if (!it->is_object())
        c.add(std::string("/") + k, std::string("key '") + k + "': expected a mapping, got " + describe(*it));
      else if (std::string(k) == "fit") study.fit = *it;
      else study.exclude = *it;
    }
  }

  // The scene part: everything but the study keys.
  bool base_ok = false;
  try {
    study.base = scene_spec_from_document(doc, kStudyKeys);
    for (auto& [k, v] : study.base.values) v = canonical_value(v);
    base_ok = true;
  } catch (const InputError& e) {
    for (const auto& m : e.messages()) c.add_raw(m);
  }
  std::optional<std::vector<solver::ParamDecl>> decls;
  if (base_ok) decls = solver::scene_parameters(study.base.scene);

  if (auto it = root.find("grid"); it == root.end()) {
    c.add("", "missing required key 'grid' (a mapping of scene keys to lists or ranges)");
  } else {
    parse_grid(c, *it, decls ? &*decls : nullptr, study.base, study);
  }
  if (!c.empty()) c.raise();
  expand(c, *decls, study);
  if (!c.empty()) c.raise();
  return study;
}

Study load_study(const std::string& path, const StudyOptions& options) {
  const Document doc = load_document(path);  // throws InputError, size-limited
  std::ifstream in(path, std::ios::binary);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return study_from_document(doc, std::move(text), options);
}

}  // namespace fracsph::campaign
