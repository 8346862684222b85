#pragma once
// RAII wrappers over the sqlite3 C API. Every statement is prepared and bound (no SQL text is
// ever built from values); every write goes through a Transaction (BEGIN IMMEDIATE), so a
// writer waits for the lock up front (busy_timeout) instead of failing in the middle.
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <variant>

struct sqlite3;
struct sqlite3_stmt;

namespace fracsph::db {

class Error : public std::runtime_error {
 public:
  Error(const std::string& what, int code) : std::runtime_error(what), code_(code) {}
  [[nodiscard]] int code() const { return code_; }
  // SQLITE_FULL: the disk (or the database's size limit) is full.
  [[nodiscard]] bool disk_full() const;

 private:
  int code_;
};

class Statement;

class Database {
 public:
  enum class Mode { ReadWrite, ReadOnly };
  // Opens (creating when ReadWrite) PATH in WAL mode with a 10 s busy timeout.
  explicit Database(const std::string& path, Mode mode = Mode::ReadWrite);
  ~Database();
  Database(const Database&) = delete;
  Database& operator=(const Database&) = delete;

  // Runs SQL text without parameters (schema, pragmas). Never with values in it.
  void exec(const std::string& sql);
  Statement prepare(const std::string& sql);
  [[nodiscard]] std::int64_t last_insert_rowid() const;
  [[nodiscard]] int changes() const;
  [[nodiscard]] int user_version();
  void set_user_version(int v);
  [[nodiscard]] sqlite3* handle() const { return db_; }
  [[nodiscard]] const std::string& path() const { return path_; }

 private:
  sqlite3* db_ = nullptr;
  std::string path_;
};

using Value = std::variant<std::monostate, std::int64_t, double, std::string>;

class Statement {
 public:
  Statement(Database& db, const std::string& sql);
  ~Statement();
  Statement(Statement&& o) noexcept;
  Statement& operator=(Statement&&) = delete;
  Statement(const Statement&) = delete;

  // Bind by 1-based index; chains.
  Statement& bind(int i, std::int64_t v);
  Statement& bind(int i, int v) { return bind(i, static_cast<std::int64_t>(v)); }
  Statement& bind(int i, double v);  // non-finite -> NULL
  Statement& bind(int i, const std::string& v);
  Statement& bind(int i, const char* v) { return bind(i, std::string(v)); }
  Statement& bind_null(int i);
  // Steps once: true while a row is available.
  bool step();
  // Steps to completion (for writes).
  void run();
  void reset();

  [[nodiscard]] bool is_null(int col) const;
  [[nodiscard]] std::int64_t int64(int col) const;
  [[nodiscard]] double real(int col) const;
  [[nodiscard]] std::string text(int col) const;
  [[nodiscard]] Value value(int col) const;

 private:
  Database* db_;
  sqlite3_stmt* stmt_ = nullptr;
};

// BEGIN IMMEDIATE ... COMMIT; rolls back if destroyed without commit().
class Transaction {
 public:
  explicit Transaction(Database& db);
  ~Transaction();
  Transaction(const Transaction&) = delete;
  Transaction& operator=(const Transaction&) = delete;
  void commit();

 private:
  Database& db_;
  bool done_ = false;
};

}  // namespace fracsph::db
