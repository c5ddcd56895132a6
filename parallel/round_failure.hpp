// A work item that threw: what is kept of it so that every rank can rethrow the same
// error. Of several failing items the one with the smallest index is reported (the same
// whatever the schedule: parallel/thread_team.hpp); the exception type survives as far as the CLI's exit codes
// need it: an InputError stays one (exit 2), std::bad_alloc stays one, anything else
// becomes a RoundError carrying its message (an internal error, exit 3).
#pragma once
#include <cstdint>
#include <exception>
#include <stdexcept>
#include <string>

namespace certimesh::parallel {

struct RoundError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct Failure {
  enum class Kind : int32_t { None = 0, Input = 1, OutOfMemory = 2, Other = 3 };
  Kind kind = Kind::None;
  int64_t index = 0;    // the item that threw (-1: the round's own machinery)
  std::string message;  // what(), with the rank it happened on when distributed
  explicit operator bool() const { return kind != Kind::None; }
  // The failure of the currently handled exception (call inside a catch block).
  static Failure current(int64_t index, const std::string& where);
  // Keeps the failure with the smaller index (then the smaller message, for determinism).
  void keep_first(const Failure& other);
  [[noreturn]] void rethrow() const;
};

}  // namespace certimesh::parallel
