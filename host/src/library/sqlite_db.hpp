#pragma once
// A small RAII wrapper over SQLite's C API (Debian's libsqlite3): a connection, a prepared
// statement and an immediate transaction. Every failure throws LibraryError naming the library
// file and SQLite's own words, so a corrupt or foreign file is a message, never a crash.

#include <sqlite3.h>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>

namespace morphomap::host::library {

/// The library cannot be opened, read or written; the message names the file and why.
class LibraryError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Database {
 public:
  /// Opens (creating when `create`) the file, waiting up to `busy_ms` for another process's lock.
  Database(const std::filesystem::path& file, bool create, int busy_ms);
  ~Database();
  Database(const Database&) = delete;
  Database& operator=(const Database&) = delete;

  /// Runs SQL that returns no rows (several statements allowed).
  void exec(const std::string& sql);
  /// The first column of the first row of `sql`, as an integer (0 when there is no row).
  std::int64_t integer(const std::string& sql);
  const std::filesystem::path& file() const { return file_; }
  sqlite3* handle() const { return db_; }
  /// "FILE: what failed: SQLite's message"
  [[noreturn]] void fail(const std::string& what) const;

 private:
  std::filesystem::path file_;
  sqlite3* db_ = nullptr;
};

class Statement {
 public:
  Statement(Database& db, const std::string& sql);
  ~Statement();
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  Statement& bind(int index, const std::string& text);
  Statement& bind(int index, std::int64_t value);
  /// True while there is a row; false when done.
  bool step();
  std::string text(int column) const;
  std::int64_t integer(int column) const;

 private:
  Database& db_;
  sqlite3_stmt* stmt_ = nullptr;
};

/// BEGIN IMMEDIATE (the write lock is taken at once, so two writers queue instead of one failing
/// at its first write); rolled back unless commit() is called.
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

}  // namespace morphomap::host::library
