// The failures a check found, the first ones kept verbatim (the checker names them on exit).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace certimesh::check {

struct Failures {
  std::vector<std::string> first;
  int64_t count = 0;
  void add(const std::string& s) {
    ++count;
    if (first.size() < 20) first.push_back(s);
  }
  void merge(const Failures& o) {
    for (const auto& s : o.first) add(s);
    count += o.count - int64_t(o.first.size());
  }
  bool empty() const { return count == 0; }
};

}  // namespace certimesh::check
