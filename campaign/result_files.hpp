#pragma once
// result.json and series.csv of one run: the files a user (and the campaign store) reads.
#include <nlohmann/json.hpp>
#include <string>

#include "solver/simulation.hpp"

namespace fracsph::campaign {

// status, reason, every scalar and text of the result, and the scene with its given values.
nlohmann::json result_to_json(const solver::SceneSpec& spec, const solver::RunResult& r);

// Writes DIR/result.json and DIR/series.csv (creating DIR), each atomically (temp + rename).
void write_result_files(const std::string& dir, const solver::SceneSpec& spec, const solver::RunResult& r);

// Writes text to path atomically: temporary file, fsync, rename, so a reader never sees half a file.
void write_file_atomically(const std::string& path, const std::string& text);

}  // namespace fracsph::campaign
