#include "meshers/io/output_file.hpp"

#include <cerrno>
#include <cstring>

#include "geometry/errors.hpp"

namespace certimesh {

OutputFile::OutputFile(std::string path) : path_(std::move(path)) {
  f_ = std::fopen(path_.c_str(), "wb");
  if (!f_) throw InputError(fmt::format("{}: cannot open for writing: {}", path_, std::strerror(errno)));
}

OutputFile::~OutputFile() {
  if (f_) std::fclose(f_);
}

void OutputFile::flush() {
  if (buf_.size() == 0) return;
  if (std::fwrite(buf_.data(), 1, buf_.size(), f_) != buf_.size())
    throw InputError(fmt::format("{}: write failed: {}", path_, std::strerror(errno)));
  buf_.clear();
}

void OutputFile::write(const void* data, size_t n) {
  if (n >= kChunk) {
    flush();
    if (std::fwrite(data, 1, n, f_) != n)
      throw InputError(fmt::format("{}: write failed: {}", path_, std::strerror(errno)));
    return;
  }
  const char* p = static_cast<const char*>(data);
  buf_.append(p, p + n);
  if (buf_.size() >= kChunk) flush();
}

void OutputFile::close() {
  if (!f_) return;
  flush();
  FILE* f = f_;
  f_ = nullptr;
  const bool bad = std::ferror(f) != 0;
  if (std::fclose(f) != 0 || bad)
    throw InputError(fmt::format("{}: write failed on close: {}", path_, std::strerror(errno)));
}

}  // namespace certimesh
