#include "app/default_scheme.hpp"

#include <filesystem>
#include <system_error>

namespace certimesh::app {

std::string default_surface_scheme(const std::string& file) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path installed = exe.parent_path().parent_path() / "share" / "certimesh" / "schemes" / file;
    if (fs::is_regular_file(installed, ec)) return installed.string();
  }
  return CERTIMESH_SOURCE_SCHEMES_DIR "/" + file;
}

}  // namespace certimesh::app
