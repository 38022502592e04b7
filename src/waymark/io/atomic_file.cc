#include <waymark/io/atomic_file.h>

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <random>
#include <string>
#include <system_error>

#include <waymark/core/error.h>

namespace waymark {
namespace {

std::string quoted(const std::filesystem::path& path) { return "'" + path.string() + "'"; }

std::filesystem::path folder_of(const std::filesystem::path& path) {
  const std::filesystem::path parent = path.parent_path();
  return parent.empty() ? std::filesystem::path(".") : parent;
}

// Creates a new empty file beside `path` and returns its name. O_EXCL makes the creation fail
// rather than reuse a name another writer holds at the same moment.
std::filesystem::path create_temporary_beside(const std::filesystem::path& path) {
  const std::filesystem::path folder = folder_of(path);
  std::error_code error;
  if (!std::filesystem::is_directory(folder, error)) {
    throw IoError("cannot write " + quoted(path) + ": the folder " + quoted(folder) +
                  " does not exist; create it first");
  }
  std::random_device entropy;
  std::mt19937_64 names(entropy());
  constexpr int kAttempts = 16;
  int last_errno = 0;
  for (int attempt = 0; attempt < kAttempts; ++attempt) {
    char suffix[17];
    std::snprintf(suffix, sizeof suffix, "%016llx", static_cast<unsigned long long>(names()));
    const std::filesystem::path candidate =
        folder / (".waymark-tmp-" + std::string(suffix) + "-" + path.filename().string());
    const int fd = ::open(candidate.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd >= 0) {
      ::close(fd);
      return candidate;
    }
    last_errno = errno;
    if (last_errno != EEXIST) break;
  }
  throw IoError("cannot write " + quoted(path) + ": cannot create a file in " + quoted(folder) +
                " (" + std::strerror(last_errno) + "); check that the folder is writable");
}

// Makes the content durable before the rename publishes it, so a power cut cannot leave an
// empty file under the final name.
void flush_to_disk(const std::filesystem::path& temporary, const std::filesystem::path& path) {
  const int fd = ::open(temporary.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) {
    throw IoError("cannot write " + quoted(path) + ": its temporary file " + quoted(temporary) +
                  " disappeared while writing");
  }
  const bool synced = ::fsync(fd) == 0;
  const int sync_errno = errno;
  ::close(fd);
  if (!synced) {
    throw IoError("cannot write " + quoted(path) + ": " + std::strerror(sync_errno) +
                  " (is the disk full?)");
  }
}

}  // namespace

void write_file_atomically(
    const std::filesystem::path& path,
    const std::function<void(const std::filesystem::path& temporary_path)>& write) {
  if (path.filename().empty()) {
    throw IoError("cannot write " + quoted(path) + ": the path names a folder, not a file");
  }
  const std::filesystem::path temporary = create_temporary_beside(path);
  try {
    write(temporary);
    flush_to_disk(temporary, path);
    std::error_code error;
    std::filesystem::rename(temporary, path, error);
    if (error) {
      throw IoError("cannot write " + quoted(path) + ": " + error.message());
    }
  } catch (...) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    throw;
  }
}

void write_file_atomically(const std::filesystem::path& path, std::string_view contents) {
  write_file_atomically(path, [&](const std::filesystem::path& temporary) {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out.write(contents.data(), static_cast<std::streamsize>(contents.size()));
    out.close();
    if (!out) {
      throw IoError("cannot write " + quoted(path) + ": writing failed (is the disk full?)");
    }
  });
}

}  // namespace waymark
