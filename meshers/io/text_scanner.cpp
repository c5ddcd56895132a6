#include "meshers/io/text_scanner.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <memory>

#include "geometry/errors.hpp"

namespace certimesh {

std::string read_file_bytes(const std::string& path) {
  std::unique_ptr<FILE, int (*)(FILE*)> f(std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!f) throw InputError(fmt::format("{}: cannot open for reading", path));
  // One allocation of the file's size (regrowing a 40 MB string costs more than parsing it);
  // then read on to EOF in case the size was wrong (a pipe, a file still being written).
  std::string data;
  if (std::fseek(f.get(), 0, SEEK_END) == 0) {
    const long size = std::ftell(f.get());
    if (size > 0) data.resize(size_t(size));
    std::rewind(f.get());
  }
  data.resize(std::fread(data.data(), 1, data.size(), f.get()));
  char buf[1 << 16];
  size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, f.get())) > 0) data.append(buf, n);
  if (std::ferror(f.get())) throw InputError(fmt::format("{}: read error", path));
  return data;
}

bool iequals(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i) {
    char x = a[i], y = b[i];
    if (x >= 'A' && x <= 'Z') x = char(x - 'A' + 'a');
    if (y >= 'A' && y <= 'Z') y = char(y - 'A' + 'a');
    if (x != y) return false;
  }
  return true;
}

TextScanner::TextScanner(std::string path, std::string_view text, char comment, int first_line)
    : path_(std::move(path)), text_(text), line_(first_line), comment_(comment) {}

void TextScanner::fail(const std::string& what) const {
  throw InputError(fmt::format("{}:{}: {}", path_, line_, what));
}

void TextScanner::skip_space() {
  while (pos_ < text_.size()) {
    const char c = text_[pos_];
    if (c == '\n') {
      ++line_;
      ++pos_;
    } else if (c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v') {
      ++pos_;
    } else if (comment_ != '\0' && c == comment_) {
      while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
    } else {
      break;
    }
  }
}

std::string_view TextScanner::next() {
  skip_space();
  const size_t start = pos_;
  while (pos_ < text_.size()) {
    const char c = text_[pos_];
    if (c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v') break;
    if (comment_ != '\0' && c == comment_) break;
    ++pos_;
  }
  return text_.substr(start, pos_ - start);
}

std::string_view TextScanner::peek() {
  const size_t p = pos_;
  const int l = line_;
  const std::string_view t = next();
  pos_ = p;
  line_ = l;
  return t;
}

bool TextScanner::at_end() {
  skip_space();
  return pos_ >= text_.size();
}

bool TextScanner::more_on_line() {
  while (pos_ < text_.size()) {
    const char c = text_[pos_];
    if (c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v') {
      ++pos_;
    } else if (comment_ != '\0' && c == comment_) {
      while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
    } else {
      return c != '\n';
    }
  }
  return false;
}

std::string_view TextScanner::token(const char* what) {
  const std::string_view t = next();
  if (t.empty()) fail(fmt::format("unexpected {}, expected {}", end_name_, what));
  return t;
}

int64_t TextScanner::integer(const char* what) {
  const std::string_view t = token(what);
  int64_t v = 0;
  const char* b = t.data();
  if (!t.empty() && t[0] == '+') ++b;
  const auto [p, ec] = std::from_chars(b, t.data() + t.size(), v);
  if (ec != std::errc() || p != t.data() + t.size())
    fail(fmt::format("expected {} (an integer), got '{}'", what, t.substr(0, 40)));
  return v;
}

int64_t TextScanner::integer_in(const char* what, int64_t lo, int64_t hi) {
  const int64_t v = integer(what);
  if (v < lo || v > hi) fail(fmt::format("{} {} out of range [{}, {}]", what, v, lo, hi));
  return v;
}

double TextScanner::real(const char* what) {
  const std::string_view t = token(what);
  double v = 0;
  const char* b = t.data();
  if (!t.empty() && t[0] == '+') ++b;
  const auto [p, ec] = std::from_chars(b, t.data() + t.size(), v);
  if (ec != std::errc() || p != t.data() + t.size())
    fail(fmt::format("expected {} (a number), got '{}'", what, t.substr(0, 40)));
  if (!std::isfinite(v)) fail(fmt::format("{} is not finite ('{}')", what, t.substr(0, 40)));
  return v;
}

void TextScanner::expect(std::string_view word, bool nocase) {
  const std::string_view t = next();
  if (nocase ? !iequals(t, word) : t != word)
    fail(fmt::format("expected '{}', got '{}'", word, t.empty() ? std::string_view(end_name_) : t.substr(0, 40)));
}

std::string_view TextScanner::rest_of_line() {
  const size_t start = pos_;
  while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
  std::string_view r = text_.substr(start, pos_ - start);
  if (pos_ < text_.size()) {
    ++pos_;
    ++line_;
  }
  return r;
}

int64_t TextScanner::count(const char* what, int64_t min_bytes) {
  const int64_t left = int64_t(text_.size() - pos_);
  const int64_t n = integer(what);
  if (n < 0) fail(fmt::format("{} {} is negative", what, n));
  if (n > 0 && n > left / (min_bytes > 0 ? min_bytes : 1) + 1)
    fail(fmt::format("{} {} is more than the rest of the file can hold", what, n));
  return n;
}

}  // namespace certimesh
