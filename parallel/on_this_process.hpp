// While an OnThisProcess lives, its thread sees a one-process session: ranks() is 1, so
// the rounds it starts (map_indexed.hpp) run on this process alone, on its threads. For a
// work item that runs a whole proof by itself (a round inside a distributed round is
// otherwise not allowed). Scopes nest; other threads are not affected.
#pragma once

namespace certimesh::parallel {

class OnThisProcess {
 public:
  OnThisProcess();
  ~OnThisProcess();
  OnThisProcess(const OnThisProcess&) = delete;
  OnThisProcess& operator=(const OnThisProcess&) = delete;
};

}  // namespace certimesh::parallel
