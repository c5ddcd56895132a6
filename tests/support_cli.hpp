// Test support: run the certimesh binary (CERTIMESH_CLI) and capture exit code, stdout and
// stderr; temporary paths unique per test process.
#pragma once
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

inline CliRun run_cli(const std::string& args) {
  const std::string err_path = temp_path("stderr");
  const std::string cmd = std::string(CERTIMESH_CLI) + " " + args + " 2>" + err_path;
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
  return {WEXITSTATUS(status), out, ss.str()};
}

}  // namespace certimesh::test_support
