// TextScanner: a whitespace tokenizer over a whole file held in memory, for the ASCII mesh
// readers. It tracks the line number so that every error reads "file:line: what", and it
// never reads past the end: a truncated file is an InputError, not a crash or a hang.
#pragma once
#include <cstdint>
#include <string>
#include <string_view>

namespace certimesh {

// The whole file as bytes; throws InputError naming the path if it cannot be read.
std::string read_file_bytes(const std::string& path);

class TextScanner {
 public:
  // `comment` starts a comment that runs to the end of the line ('\0' for none).
  // `first_line` numbers the first line of `text` (for a scanner over one line of a file).
  TextScanner(std::string path, std::string_view text, char comment = '\0', int first_line = 1);

  // Next token, or an empty view at end of input.
  std::string_view next();
  // Next token; throws "expected <what>" at end of input.
  std::string_view token(const char* what);
  // Peeks without consuming (same rules as next()).
  std::string_view peek();
  bool at_end();
  // True if another token follows on the current line (skips blanks and a comment, not '\n').
  bool more_on_line();

  int64_t integer(const char* what);
  // An integer in [lo, hi]; the message names `what` and the range.
  int64_t integer_in(const char* what, int64_t lo, int64_t hi);
  // A finite double (NaN and infinities are rejected: they poison every measure).
  double real(const char* what);
  // Consumes a token that must equal `word` (case-insensitive when `nocase`).
  void expect(std::string_view word, bool nocase = false);

  // Rest of the current line (after the last token), consumed up to and including '\n'.
  std::string_view rest_of_line();

  // A declared element count must be plausible for the bytes left (each element needs at
  // least `min_bytes`), so a lying header cannot make us allocate gigabytes.
  int64_t count(const char* what, int64_t min_bytes);

  // What running out of text is called in messages ("end of file" unless set).
  void set_end_name(const char* name) { end_name_ = name; }
  int line() const { return line_; }
  const std::string& path() const { return path_; }
  [[noreturn]] void fail(const std::string& what) const;

 private:
  void skip_space();
  std::string path_;
  std::string_view text_;
  size_t pos_ = 0;
  int line_ = 1;
  char comment_;
  const char* end_name_ = "end of file";
};

// Case-insensitive equality, for keywords.
bool iequals(std::string_view a, std::string_view b);

}  // namespace certimesh
