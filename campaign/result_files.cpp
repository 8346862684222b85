#include "campaign/result_files.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "solver/params.hpp"

namespace fracsph::campaign {

namespace {
nlohmann::json value_to_json(const solver::ParamValue& v) {
  if (std::holds_alternative<double>(v)) return std::get<double>(v);
  if (std::holds_alternative<bool>(v)) return std::get<bool>(v);
  return std::get<std::string>(v);
}
}  // namespace

nlohmann::json result_to_json(const solver::SceneSpec& spec, const solver::RunResult& r) {
  nlohmann::json j;
  j["status"] = r.status;
  j["reason"] = r.reason;
  j["scene"] = spec.scene;
  nlohmann::json params = nlohmann::json::object();
  for (const auto& [k, v] : spec.values) params[k] = value_to_json(v);
  j["parameters"] = params;
  // A quantity that does not exist for this run (a fit without a spread, a ratio of nothing)
  // is left out and named, so no NaN or infinity reaches result.json or the store.
  std::string undefined;
  for (const auto& [k, v] : r.scalars) {
    if (std::isfinite(v)) j[k] = v;
    else undefined += (undefined.empty() ? "" : ", ") + k;
  }
  for (const auto& [k, v] : r.texts) j[k] = v;
  if (!undefined.empty()) j["undefined_results"] = undefined + " (not finite for this run)";
  return j;
}

void write_file_atomically(const std::string& path, const std::string& text) {
  const std::filesystem::path target(path);
  if (target.has_parent_path()) std::filesystem::create_directories(target.parent_path());
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write " + tmp);
    out << text;
    if (!out.flush()) throw std::runtime_error("cannot write " + tmp);
  }
  const int fd = ::open(tmp.c_str(), O_RDONLY);
  if (fd >= 0) {
    ::fsync(fd);
    ::close(fd);
  }
  std::filesystem::rename(tmp, target);
}

void write_result_files(const std::string& dir, const solver::SceneSpec& spec, const solver::RunResult& r) {
  std::filesystem::create_directories(dir);
  write_file_atomically(dir + "/result.json", result_to_json(spec, r).dump(2) + "\n");
  std::ostringstream csv;
  csv.precision(17);
  for (std::size_t c = 0; c < r.series.columns.size(); ++c) csv << (c ? "," : "") << r.series.columns[c];
  csv << "\n";
  for (const auto& row : r.series.rows) {
    for (std::size_t c = 0; c < row.size(); ++c) csv << (c ? "," : "") << row[c];
    csv << "\n";
  }
  write_file_atomically(dir + "/series.csv", csv.str());
}

}  // namespace fracsph::campaign
