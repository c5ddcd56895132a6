// The failures a check found: every one counted, the first ones kept verbatim, and the
// names of the checks that failed (the checker names them on exit).
#pragma once
#include <cstdint>
#include <set>
#include <string>
#include <vector>

namespace certimesh::check {

struct Failures {
  std::vector<std::string> first;
  std::set<std::string> checks;
  int64_t count = 0;
  // check: the name of the check that failed ("tiling", "leaf test", "bound", ...).
  void add(const std::string& check, const std::string& what) {
    ++count;
    checks.insert(check);
    if (first.size() < 20) first.push_back(check + ": " + what);
  }
  void merge(const Failures& o) {
    for (const auto& s : o.first)
      if (first.size() < 20) first.push_back(s);
    checks.insert(o.checks.begin(), o.checks.end());
    count += o.count;
  }
  bool empty() const { return count == 0; }
};

}  // namespace certimesh::check
