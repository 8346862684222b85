#include "campaign/result_files.hpp"

#include <fcntl.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include "db/fault_seam.hpp"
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
    if (std::isfinite(v))
      j[k] = v;
    else
      undefined += (undefined.empty() ? "" : ", ") + k;
  }
  for (const auto& [k, v] : r.texts) j[k] = v;
  if (!undefined.empty()) j["undefined_results"] = undefined + " (not finite for this run)";
  return j;
}

void write_file_atomically(const std::string& path, const std::string& text) {
  const std::filesystem::path target(path);
  if (target.has_parent_path()) std::filesystem::create_directories(target.parent_path());
  const std::string tmp = path + ".tmp";
  // A failed write (a full disk, say) names the file and the cause, and leaves no partial
  // file behind: the target keeps its old content.
  auto fail = [&tmp](int err) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    throw std::system_error(std::error_code(err, std::generic_category()), "cannot write " + tmp);
  };
  if (db::disk_full_fault(db::FaultTarget::Results)) fail(ENOSPC);
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) fail(errno);
    errno = 0;
    out << text;
    if (!out.flush()) fail(errno ? errno : EIO);
  }
  const int fd = ::open(tmp.c_str(), O_RDONLY);
  if (fd >= 0) {
    const int rc = ::fsync(fd);
    const int err = errno;
    ::close(fd);
    if (rc != 0) fail(err);
  }
  std::filesystem::rename(tmp, target);
}

bool is_no_space(const std::error_code& ec) {
  return ec == std::errc::no_space_on_device || (ec.category() == std::generic_category() && ec.value() == EDQUOT);
}

bool no_space_left(const std::string& path) {
  if (db::disk_full_fault(db::FaultTarget::Results)) return true;
  struct statvfs st {};
  if (::statvfs(path.c_str(), &st) != 0) return false;
  // root may write into the blocks reserved for it, so for root those count as free.
  const auto blocks = ::geteuid() == 0 ? st.f_bfree : st.f_bavail;
  return static_cast<double>(blocks) * static_cast<double>(st.f_frsize) < 1024.0 * 1024.0;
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
