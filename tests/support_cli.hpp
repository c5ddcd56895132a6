// Test support: run the certimesh binary (CERTIMESH_CLI), or another program, and capture exit code, stdout and
// stderr; temporary paths unique per test process.
#pragma once
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace certimesh::test_support {

struct CliRun {
  int code;
  std::string out, err;
};

inline std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("certimesh-test-" + std::to_string(::getpid()) + "-" + name)).string();
}

// Runs `program args` (a shell command line) and captures what it writes.
inline CliRun run_program(const std::string& program, const std::string& args) {
  const std::string err_path = temp_path("stderr");
  const std::string cmd = program + " " + args + " 2>" + err_path;
  FILE* p = popen(cmd.c_str(), "r");
  std::string out;
  std::array<char, 4096> buf;
  size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) out.append(buf.data(), n);
  const int status = pclose(p);
  std::ifstream e(err_path);
  std::stringstream ss;
  ss << e.rdbuf();
  std::filesystem::remove(err_path);
  CliRun r{WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status), out, ss.str()};
  // A sanitizer finding in the program fails the test whatever exit code it expects (the
  // sanitizer build: tests/CMakeLists.txt makes every finding exit 99 and print a report).
  bool finding = r.code == 99;
  for (const char* report : {"ERROR: AddressSanitizer", "ERROR: LeakSanitizer", ": runtime error: "}) finding = finding || r.err.find(report) != std::string::npos;
  if (finding) ADD_FAILURE() << "sanitizer finding in `" << cmd << "` (exit " << r.code << "):\n" << r.err;
  return r;
}

inline CliRun run_cli(const std::string& args) { return run_program(CERTIMESH_CLI, args); }

}  // namespace certimesh::test_support
