#pragma once
// The campaign database schema, versioned in PRAGMA user_version. migrate() brings a database
// of any older version up to kSchemaVersion, one step per transaction; a newer database (from a
// later fracsph) is refused rather than guessed at.
#include "db/sqlite.hpp"

namespace fracsph::db {

inline constexpr int kSchemaVersion = 2;

// Creates or upgrades the schema. Throws Error for a database newer than this program.
void migrate(Database& db);

}  // namespace fracsph::db
