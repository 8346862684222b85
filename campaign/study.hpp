#pragma once
// Study files: a scene file plus
//
//   study: fig5-smooth-wall              # required; [A-Za-z0-9_.-], not starting with '.' or '-'
//   grid:                                # required; the Cartesian product of its axes
//     bond: [0.14, 0.28]                 #   a list of values
//     inclination_deg: {from: 10, to: 90, count: 9}   # a range by count (ends included)
//     wall.s_fs: {from: 0.01, to: 0.05, step: 0.01}   # a range by step (ends included)
//     zip:                               #   axes that vary together (one factor of the product)
//       - {fluid.s_ff: [0.04, 0.05], fluid.viscosity: [0.03, 0.04]}
//   series_points: 200                   # optional; time-series samples kept per job
//   fit: {...}                           # optional mappings, stored verbatim for the fit stage
//   exclude: {...}
//
// Everything is validated before anything is written; every expanded job's values are checked
// against the scene's declarations. Errors are InputError messages that name the file, the line
// (YAML) or JSON Pointer (JSON), the key and the allowed range.
#include <cstddef>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "campaign/document.hpp"
#include "solver/simulation.hpp"

namespace fracsph::campaign {

inline constexpr std::size_t kDefaultMaxJobs = 100000;
inline constexpr std::size_t kHardMaxJobs = 10000000;  // even with --allow-large
inline constexpr std::size_t kMaxAxisValues = 1000000;

struct StudyOptions {
  bool allow_large = false;
  std::size_t max_jobs = kDefaultMaxJobs;
};

struct GridAxis {
  std::string key;      // dotted scene key
  std::string pointer;  // JSON Pointer of the axis in the file
  std::vector<solver::ParamValue> values;  // canonical
  std::vector<std::string> value_pointers; // where each value is written (the axis for ranges)
};

// One factor of the Cartesian product: a single axis, or a zip group of equally long axes.
struct GridFactor {
  std::vector<GridAxis> axes;
  [[nodiscard]] std::size_t size() const { return axes.empty() ? 0 : axes.front().values.size(); }
};

struct JobSpec {
  std::string id;        // SHA-256 hex (campaign/job_id.hpp)
  std::size_t seq = 0;   // position in the expansion
  solver::SceneSpec spec;  // base values with the grid point, canonical
};

struct Study {
  std::string name;
  std::string path;
  std::string text;        // the file as given
  std::string text_hash;   // SHA-256 of text
  solver::SceneSpec base;  // the scene part (canonical values)
  std::vector<GridFactor> factors;
  nlohmann::json fit = nullptr, exclude = nullptr;
  int series_points = 200;
  std::vector<JobSpec> jobs;
};

// Reads, validates and expands a study file. Throws InputError only.
Study load_study(const std::string& path, const StudyOptions& options = {});
Study study_from_document(const Document& doc, std::string text, const StudyOptions& options = {});

// true for a safe study name: [A-Za-z0-9_.-]{1,100}, not starting with '.' or '-'.
bool is_safe_study_name(const std::string& name);

// nlohmann form of a parameter map (numbers, booleans, texts).
nlohmann::json values_to_json(const std::map<std::string, solver::ParamValue>& values);
std::map<std::string, solver::ParamValue> values_from_json(const nlohmann::json& j);

}  // namespace fracsph::campaign
