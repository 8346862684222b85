#pragma once
// A fault seam for the tests of a full disk. When the environment variable
// FRACSPH_FAULT_DISK_FULL names a file and that file exists, writes fail as on a full disk:
// the store's (SQLite through a VFS shim: SQLITE_FULL from every write of the database, its
// journal and WAL) and the result files' (campaign/result_files.cpp: ENOSPC). Removing the file
// is "space freed". The file's first word picks whose writes fail: "store", "results", or both
// (anything else). Without the variable (every real run) nothing changes: the default VFS is
// used and the check is one cached getenv.
#include <string>

namespace fracsph::db {

enum class FaultTarget { Store, Results };

// True while the fault is on for TARGET (the variable is set, its file exists and names it).
bool disk_full_fault(FaultTarget target);

// The VFS name to open databases with: the shim's when the variable is set, else nullptr (the
// default VFS).
const char* fault_seam_vfs();

}  // namespace fracsph::db
