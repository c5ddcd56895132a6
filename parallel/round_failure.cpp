#include "parallel/round_failure.hpp"

#include <new>

#include "geometry/errors.hpp"

namespace certimesh::parallel {

Failure Failure::current(int64_t index, const std::string& where) {
  Failure f;
  f.index = index;
  try {
    throw;
  } catch (const InputError& e) {
    f.kind = Kind::Input;
    f.message = e.what();
  } catch (const std::bad_alloc&) {
    f.kind = Kind::OutOfMemory;
  } catch (const std::exception& e) {
    f.kind = Kind::Other;
    f.message = where + e.what();
  } catch (...) {
    f.kind = Kind::Other;
    f.message = where + "an exception that is not a std::exception";
  }
  return f;
}

void Failure::keep_first(const Failure& other) {
  if (!other) return;
  if (!*this || other.index < index || (other.index == index && other.message < message)) *this = other;
}

void Failure::rethrow() const {
  switch (kind) {
    case Kind::Input:
      throw InputError(message);
    case Kind::OutOfMemory:
      throw std::bad_alloc();
    default:
      throw RoundError(message);
  }
}

}  // namespace certimesh::parallel
