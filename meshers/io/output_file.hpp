// OutputFile: a write-only file fed through an in-memory buffer in large chunks, so the
// ASCII writers cost one fmt::format_to per number and one fwrite per megabyte. Every
// failure (open, write, close) is an InputError naming the path: an unwritable -o is bad
// usage, and a full disk must not leave a silently truncated mesh behind.
#pragma once
#include <fmt/format.h>

#include <cstdio>
#include <string>
#include <string_view>

namespace certimesh {

class OutputFile {
 public:
  explicit OutputFile(std::string path);  // opens (binary mode) or throws InputError
  ~OutputFile();                          // closes without throwing; call close() to check
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  template <class... Args>
  void print(fmt::format_string<Args...> f, Args&&... args) {
    fmt::format_to(std::back_inserter(buf_), f, std::forward<Args>(args)...);
    if (buf_.size() >= kChunk) flush();
  }
  void write(std::string_view bytes) { write(bytes.data(), bytes.size()); }
  void write(const void* data, size_t n);
  // Flushes and closes; throws InputError on any pending write error.
  void close();
  const std::string& path() const { return path_; }

 private:
  static constexpr size_t kChunk = size_t(1) << 20;
  void flush();
  std::string path_;
  FILE* f_ = nullptr;
  fmt::memory_buffer buf_;
};

}  // namespace certimesh
