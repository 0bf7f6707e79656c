#include "ibis/core/data_files.h"

#include <cstdlib>
#include <filesystem>

namespace ibis {

std::string shippedDataFile(const std::string& relative_path) {
  namespace fs = std::filesystem;
  if (const char* dir = std::getenv("IBIS_DATA_DIR"); dir != nullptr && *dir != '\0')
    return (fs::path(dir) / relative_path).string();
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path beside = exe.parent_path().parent_path() / IBIS_INSTALL_DATADIR / "ibis";
    if (fs::is_directory(beside, ec)) return (beside / relative_path).string();
  }
  if (fs::is_directory(IBIS_SOURCE_DIR "/experiments", ec)) return (fs::path(IBIS_SOURCE_DIR) / relative_path).string();
  return (fs::path(IBIS_INSTALL_FULL_DATADIR) / "ibis" / relative_path).string();
}

}  // namespace ibis
