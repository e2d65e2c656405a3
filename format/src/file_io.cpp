/// @file file_io.cpp
/// Whole-file reads and crash-safe writes. writeFileAtomic follows the classic POSIX recipe:
/// write a temporary file in the target's folder, fsync it, rename() it over the target (atomic
/// within one file system), then fsync the folder so the rename itself is durable. A writer killed
/// at any moment leaves either the old file or the new one, plus at most a temporary named
/// ".<name>.tmp-<pid>-<n>" that removeStaleTemporaries() deletes once <pid> is gone.

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <string>
#include <system_error>

#include "nav/format/container.h"

namespace nav {

namespace {

namespace fs = std::filesystem;

std::atomic<uint64_t> g_temporaryCounter{0};

std::string errnoText(int error) { return std::strerror(error); }

Error ioError(const fs::path& path, const std::string& what, int error) {
  return makeError(ErrorKind::Io, path.string() + ": " + what + ": " + errnoText(error));
}

std::string temporaryPrefix(const fs::path& path) {
  std::string prefix = path.filename().string();
  prefix.insert(prefix.begin(), '.');
  prefix.append(".tmp-");
  return prefix;
}

fs::path folderOf(const fs::path& path) {
  fs::path folder = path.parent_path();
  return folder.empty() ? fs::path(".") : folder;
}

// Writes all of `bytes` to `fd`, retrying short writes and EINTR; returns 0 or an errno.
int writeAll(int fd, std::span<const uint8_t> bytes) {
  size_t done = 0;
  while (done < bytes.size()) {
    ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      return errno;
    }
    done += static_cast<size_t>(n);
  }
  return 0;
}

// Writes and syncs the temporary file; on failure it is removed and the errno returned.
int writeTemporary(const fs::path& temporary, std::span<const uint8_t> bytes) {
  int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) return errno;
  int error = writeAll(fd, bytes);
  if (error == 0 && ::fsync(fd) != 0) error = errno;
  if (::close(fd) != 0 && error == 0) error = errno;
  if (error != 0) ::unlink(temporary.c_str());
  return error;
}

void syncFolder(const fs::path& folder) {
  int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;  // the rename happened; durability of the folder entry is best effort
  (void)::fsync(fd);
  ::close(fd);
}

bool processAlive(long pid) {
  if (pid <= 0) return false;
  return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM;
}

}  // namespace

Result<std::vector<uint8_t>> readFileBytes(const fs::path& path) {
  std::error_code ec;
  fs::file_status status = fs::status(path, ec);
  if (ec || !fs::exists(status)) return makeError(ErrorKind::InvalidInput, path.string() + ": no such file");
  if (fs::is_directory(status)) return makeError(ErrorKind::InvalidInput, path.string() + ": is a directory, not a file");
  if (!fs::is_regular_file(status)) return makeError(ErrorKind::InvalidInput, path.string() + ": not a regular file");
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) return ioError(path, "cannot open", errno);
  std::streamoff size = in.tellg();
  if (size < 0) return makeError(ErrorKind::Io, path.string() + ": cannot read its size");
  std::vector<uint8_t> bytes(static_cast<size_t>(size));
  in.seekg(0);
  if (!bytes.empty() && !in.read(reinterpret_cast<char*>(bytes.data()), size)) {
    return makeError(ErrorKind::Io, path.string() + ": read failed");
  }
  return bytes;
}

Result<NavFile> readNavFile(const fs::path& path) {
  Result<std::vector<uint8_t>> bytes = readFileBytes(path);
  if (!bytes.ok()) return bytes.error();
  return parseNavFile(std::move(bytes.value()), path.string());
}

Status writeFileAtomic(const fs::path& path, std::span<const uint8_t> bytes) {
  if (path.filename().empty()) return makeError(ErrorKind::InvalidInput, path.string() + ": not a file name");
  std::error_code ec;
  if (fs::is_directory(path, ec)) return makeError(ErrorKind::InvalidInput, path.string() + ": is a directory");
  const fs::path folder = folderOf(path);
  const std::string temporaryName = temporaryPrefix(path) + std::to_string(::getpid()) + "-" +
                                    std::to_string(g_temporaryCounter.fetch_add(1));
  const fs::path temporary = folder / temporaryName;
  if (int error = writeTemporary(temporary, bytes); error != 0) return ioError(path, "cannot write " + temporary.string(), error);
  if (::rename(temporary.c_str(), path.c_str()) != 0) {
    int error = errno;
    ::unlink(temporary.c_str());
    return ioError(path, "cannot replace", error);
  }
  syncFolder(folder);
  return {};
}

void removeStaleTemporaries(const fs::path& path) {
  const std::string prefix = temporaryPrefix(path);
  std::error_code ec;
  for (const fs::directory_entry& entry : fs::directory_iterator(folderOf(path), ec)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind(prefix, 0) != 0) continue;
    // The rest is "<pid>-<n>"; a temporary of a live writer is left alone.
    const std::string rest = name.substr(prefix.size());
    char* end = nullptr;
    long pid = std::strtol(rest.c_str(), &end, 10);
    if (end == rest.c_str() || *end != '-') continue;
    if (processAlive(pid)) continue;
    std::error_code removeError;
    fs::remove(entry.path(), removeError);
  }
}

}  // namespace nav
