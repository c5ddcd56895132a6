// Test support: real surface models from Debian's libcgal-demo data tarball, extracted on
// demand into a per-process directory that is removed at exit.
#pragma once
#include <cstdlib>
#include <filesystem>
#include <string>
#include <system_error>

#include "support_cli.hpp"

namespace certimesh::test_support {

inline constexpr const char* kCgalData = "/usr/share/doc/libcgal-dev/data.tar.gz";

// Removes this process's extracted models at exit.
inline struct ModelsDir {
  ~ModelsDir() {
    std::error_code ec;
    std::filesystem::remove_all(temp_path("models"), ec);
  }
} models_dir;

// The path of data/meshes/NAME extracted from libcgal-demo's tarball, or "" without it.
inline std::string cgal_model(const std::string& name) {
  namespace fs = std::filesystem;
  const fs::path dir = temp_path("models");
  const fs::path out = dir / "data" / "meshes" / name;
  if (fs::exists(out)) return out.string();
  if (!fs::exists(kCgalData)) return "";
  fs::create_directories(dir);
  const std::string cmd = "tar xzf " + std::string(kCgalData) + " -C " + dir.string() + " data/meshes/" + name;
  if (std::system(cmd.c_str()) != 0) return "";
  return out.string();
}

}  // namespace certimesh::test_support
