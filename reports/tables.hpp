#pragma once
// Tables of results and their three text forms: CSV (RFC 4180, numbers round-trip exact),
// JSON (an array of objects, null for a missing value) and Markdown (a pipe table for a paper,
// numbers to 6 significant digits). The exported tables of a campaign are built here too.
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include <nlohmann/json.hpp>

#include "reports/campaign_data.hpp"
#include "reports/scaling_fit.hpp"

namespace fracsph::reports {

using Cell = std::variant<std::monostate, double, std::string>;

struct Table {
  std::string title;
  std::vector<std::string> columns;
  std::vector<std::vector<Cell>> rows;

  void add_row(std::vector<Cell> row);  // pads or rejects (std::invalid_argument) a wrong width
  [[nodiscard]] std::string csv() const;
  [[nodiscard]] nlohmann::json json() const;
  [[nodiscard]] std::string markdown() const;
  [[nodiscard]] std::string html() const;
};

Cell number_cell(const std::optional<double>& v);  // empty for nullopt and non-finite

// Exported tables (`fracsph export DIR --what ...`).
Table fits_table(const std::vector<ScalingFit>& fits);
Table exclusions_table(const std::vector<ScalingFit>& fits);
Table results_table(const CampaignData& c);         // one row per job, every scalar and text
Table contact_angles_table(const CampaignData& c);  // wall scenes
Table surface_tension_table(const CampaignData& c); // zero-gravity droplets

// Formats: "csv" | "json" | "md"; throws std::invalid_argument for anything else.
std::string render(const Table& t, const std::string& format);

}  // namespace fracsph::reports
