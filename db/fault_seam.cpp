#include "db/fault_seam.hpp"

#include <sqlite3.h>

#include <cstdlib>
#include <fstream>
#include <mutex>

namespace fracsph::db {

namespace {

const char* flag_file() {
  static const char* const path = std::getenv("FRACSPH_FAULT_DISK_FULL");
  return path && *path ? path : nullptr;
}

// The shim: every file is the default VFS's file, with xWrite refusing (SQLITE_FULL) while the
// fault is on for the store. The wrapped file sits right after our header in the
// sqlite3_file block SQLite allocates (szOsFile = ours + the real VFS's).
struct ShimFile {
  sqlite3_file base;
  sqlite3_file* real() { return reinterpret_cast<sqlite3_file*>(this + 1); }
};

sqlite3_vfs* real_vfs = nullptr;
sqlite3_vfs shim_vfs{};
sqlite3_io_methods shim_io{};

sqlite3_file* real_of(sqlite3_file* f) { return reinterpret_cast<ShimFile*>(f)->real(); }

int shim_close(sqlite3_file* f) { return real_of(f)->pMethods->xClose(real_of(f)); }
int shim_read(sqlite3_file* f, void* buf, int n, sqlite3_int64 off) {
  return real_of(f)->pMethods->xRead(real_of(f), buf, n, off);
}
int shim_write(sqlite3_file* f, const void* buf, int n, sqlite3_int64 off) {
  if (disk_full_fault(FaultTarget::Store)) return SQLITE_FULL;
  return real_of(f)->pMethods->xWrite(real_of(f), buf, n, off);
}
int shim_truncate(sqlite3_file* f, sqlite3_int64 size) { return real_of(f)->pMethods->xTruncate(real_of(f), size); }
int shim_sync(sqlite3_file* f, int flags) { return real_of(f)->pMethods->xSync(real_of(f), flags); }
int shim_file_size(sqlite3_file* f, sqlite3_int64* size) { return real_of(f)->pMethods->xFileSize(real_of(f), size); }
int shim_lock(sqlite3_file* f, int level) { return real_of(f)->pMethods->xLock(real_of(f), level); }
int shim_unlock(sqlite3_file* f, int level) { return real_of(f)->pMethods->xUnlock(real_of(f), level); }
int shim_check_reserved(sqlite3_file* f, int* out) { return real_of(f)->pMethods->xCheckReservedLock(real_of(f), out); }
int shim_file_control(sqlite3_file* f, int op, void* arg) {
  return real_of(f)->pMethods->xFileControl(real_of(f), op, arg);
}
int shim_sector_size(sqlite3_file* f) { return real_of(f)->pMethods->xSectorSize(real_of(f)); }
int shim_device(sqlite3_file* f) { return real_of(f)->pMethods->xDeviceCharacteristics(real_of(f)); }
int shim_shm_map(sqlite3_file* f, int page, int size, int extend, void volatile** out) {
  return real_of(f)->pMethods->xShmMap(real_of(f), page, size, extend, out);
}
int shim_shm_lock(sqlite3_file* f, int offset, int n, int flags) {
  return real_of(f)->pMethods->xShmLock(real_of(f), offset, n, flags);
}
void shim_shm_barrier(sqlite3_file* f) { real_of(f)->pMethods->xShmBarrier(real_of(f)); }
int shim_shm_unmap(sqlite3_file* f, int del) { return real_of(f)->pMethods->xShmUnmap(real_of(f), del); }
int shim_fetch(sqlite3_file* f, sqlite3_int64 off, int n, void** out) {
  return real_of(f)->pMethods->xFetch(real_of(f), off, n, out);
}
int shim_unfetch(sqlite3_file* f, sqlite3_int64 off, void* p) {
  return real_of(f)->pMethods->xUnfetch(real_of(f), off, p);
}

int shim_open(sqlite3_vfs*, const char* name, sqlite3_file* f, int flags, int* out_flags) {
  auto* s = reinterpret_cast<ShimFile*>(f);
  s->base.pMethods = nullptr;
  s->real()->pMethods = nullptr;
  const int rc = real_vfs->xOpen(real_vfs, name, s->real(), flags, out_flags);
  // SQLite calls xClose whenever pMethods is set, even after a failed open: ours is set exactly
  // when the real file's is, so a half-opened real file is closed too.
  if (s->real()->pMethods) s->base.pMethods = &shim_io;
  return rc;
}

void register_shim() {
  real_vfs = sqlite3_vfs_find(nullptr);
  shim_io.iVersion = 3;  // as the default (unix) VFS's files: xShm* and xFetch are forwarded
  shim_io.xClose = shim_close;
  shim_io.xRead = shim_read;
  shim_io.xWrite = shim_write;
  shim_io.xTruncate = shim_truncate;
  shim_io.xSync = shim_sync;
  shim_io.xFileSize = shim_file_size;
  shim_io.xLock = shim_lock;
  shim_io.xUnlock = shim_unlock;
  shim_io.xCheckReservedLock = shim_check_reserved;
  shim_io.xFileControl = shim_file_control;
  shim_io.xSectorSize = shim_sector_size;
  shim_io.xDeviceCharacteristics = shim_device;
  shim_io.xShmMap = shim_shm_map;
  shim_io.xShmLock = shim_shm_lock;
  shim_io.xShmBarrier = shim_shm_barrier;
  shim_io.xShmUnmap = shim_shm_unmap;
  shim_io.xFetch = shim_fetch;
  shim_io.xUnfetch = shim_unfetch;
  shim_vfs = *real_vfs;  // every other method (names, access, delete, time) is the real VFS's
  shim_vfs.zName = "fracsph_fault_seam";
  shim_vfs.szOsFile = static_cast<int>(sizeof(ShimFile)) + real_vfs->szOsFile;
  shim_vfs.pNext = nullptr;
  shim_vfs.xOpen = shim_open;
  sqlite3_vfs_register(&shim_vfs, 0);
}

}  // namespace

bool disk_full_fault(FaultTarget target) {
  const char* path = flag_file();
  if (!path) return false;
  std::ifstream in(path);
  if (!in) return false;
  std::string word;
  in >> word;
  if (word == "store") return target == FaultTarget::Store;
  if (word == "results") return target == FaultTarget::Results;
  return true;
}

const char* fault_seam_vfs() {
  if (!flag_file()) return nullptr;
  static std::once_flag once;
  std::call_once(once, register_shim);
  return shim_vfs.zName;
}

}  // namespace fracsph::db
