#include "wcmps/io/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace wcmps {

namespace fs = std::filesystem;

void writeAtomically(const fs::path& target, const std::function<void(const fs::path&)>& write) {
  fs::path temporary = target;
  temporary += ".tmp";
  try {
    write(temporary);
    const int fd = ::open(temporary.c_str(), O_RDONLY);
    if (fd < 0) throw OutputError(target.string() + ": written file vanished: " + std::strerror(errno));
    const int synced = ::fsync(fd);
    ::close(fd);
    if (synced != 0) throw OutputError(target.string() + ": cannot flush to disk: " + std::strerror(errno));
    std::error_code ec;
    fs::rename(temporary, target, ec);
    if (ec) throw OutputError(target.string() + ": cannot rename into place: " + ec.message());
  } catch (...) {
    std::error_code ignored;
    fs::remove(temporary, ignored);
    throw;
  }
}

}  // namespace wcmps
