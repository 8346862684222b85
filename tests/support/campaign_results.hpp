#pragma once
// Test support: a campaign's stored results as text, to compare two campaigns bit for bit.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <string>

#include "campaign/store.hpp"

namespace fracsph::testing {

using Results = std::map<std::string, std::map<std::string, std::string>>;  // job -> name -> value

// Every result (but wall time) and every series value of the campaign in DIR, as text.
inline Results results_of(const std::filesystem::path& dir) {
  campaign::Store s((dir / "campaign.db").string(), true);
  Results out;
  auto q = s.db().prepare(
      "SELECT job, name, CASE WHEN value IS NULL THEN COALESCE(text, 'null') ELSE printf('%.17g', value) END "
      "FROM results");
  while (q.step())
    if (q.text(1) != "wall_seconds") {
      EXPECT_TRUE(out[q.text(0)].emplace(q.text(1), q.text(2)).second) << "a result twice";
    }
  auto ser = s.db().prepare("SELECT job, sample, \"column\", printf('%.17g', value) FROM series");
  while (ser.step()) out[ser.text(0)]["series:" + std::to_string(ser.int64(1)) + ":" + ser.text(2)] = ser.text(3);
  return out;
}

}  // namespace fracsph::testing
