#pragma once
// result.json and series.csv of one run: the files a user (and the campaign store) reads.
#include <nlohmann/json.hpp>
#include <string>
#include <system_error>

#include "solver/simulation.hpp"

namespace fracsph::campaign {

// status, reason, every scalar and text of the result, and the scene with its given values.
nlohmann::json result_to_json(const solver::SceneSpec& spec, const solver::RunResult& r);

// Writes DIR/result.json and DIR/series.csv (creating DIR), each atomically (temp + rename).
void write_result_files(const std::string& dir, const solver::SceneSpec& spec, const solver::RunResult& r);

// Writes text to path atomically: temporary file, fsync, rename, so a reader never sees half a file.
void write_file_atomically(const std::string& path, const std::string& text);

// A write that failed for lack of space (ENOSPC, EDQUOT): write_file_atomically throws
// std::system_error with the cause's code.
bool is_no_space(const std::error_code& ec);
// True when the file system holding PATH has less than 1 MiB left, or the fault seam's full
// disk is on (db/fault_seam.hpp): a failure then is taken as the disk's, not the job's.
bool no_space_left(const std::string& path);

}  // namespace fracsph::campaign
