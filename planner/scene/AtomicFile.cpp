#include "scene/AtomicFile.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <optional>
#include <string>

#include "error/InputError.h"

namespace pivot {
namespace {

[[noreturn]] void fail(const std::filesystem::path& file, const std::string& why) {
  throw InputError(file.string() + ": cannot write: " + why);
}

std::string errnoText() {
  return std::strerror(errno);
}

// Writes all of `bytes` to `fd`, retrying short writes and interruptions.
bool writeAll(int fd, std::string_view bytes) {
  while (!bytes.empty()) {
    const ssize_t n = ::write(fd, bytes.data(), bytes.size());
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    bytes.remove_prefix(static_cast<std::size_t>(n));
  }
  return true;
}

// A file descriptor closed when it goes out of scope.
struct Fd {
  int fd = -1;
  ~Fd() {
    if (fd >= 0) ::close(fd);
  }
  bool close() {
    const int f = fd;
    fd = -1;
    return ::close(f) == 0;
  }
};

// The file a path names once symbolic links are followed (the path itself when it does not
// exist yet; a dangling link gives its target, so the target is created).
std::filesystem::path followLinks(const std::filesystem::path& file) {
  std::filesystem::path p = file;
  for (int hops = 0; hops < 40; ++hops) {
    std::error_code ec;
    if (!std::filesystem::is_symlink(p, ec)) return p;
    const std::filesystem::path target = std::filesystem::read_symlink(p, ec);
    if (ec) fail(file, "cannot read the symbolic link: " + ec.message());
    p = target.is_absolute() ? target : p.parent_path() / target;
  }
  fail(file, "too many levels of symbolic links");
}

// The folder a file is in ("." for a bare name).
std::filesystem::path folderOf(const std::filesystem::path& file) {
  return file.parent_path().empty() ? std::filesystem::path(".") : file.parent_path();
}

// What a (link-followed) path names, for deciding how to write it.
enum class Kind { Missing, Regular, Stream, Directory, Other };

Kind kindOf(const std::filesystem::path& file, const std::filesystem::path& target, mode_t* mode) {
  struct stat st {};
  if (::stat(target.c_str(), &st) != 0) {
    if (errno != ENOENT) fail(file, errnoText());
    return Kind::Missing;
  }
  *mode = st.st_mode & 07777;
  if (S_ISREG(st.st_mode)) return Kind::Regular;
  if (S_ISCHR(st.st_mode) || S_ISFIFO(st.st_mode)) return Kind::Stream;
  if (S_ISDIR(st.st_mode)) return Kind::Directory;
  return Kind::Other;
}

[[noreturn]] void refuse(const std::filesystem::path& file, Kind kind) {
  fail(file, kind == Kind::Directory ? "is a directory" : "not a regular file, a device or a FIFO");
}

void writeInto(const std::filesystem::path& file, const std::filesystem::path& target,
               std::string_view bytes) {
  Fd out{::open(target.c_str(), O_WRONLY | O_CLOEXEC)};
  if (out.fd < 0) fail(file, errnoText());
  if (!writeAll(out.fd, bytes)) fail(file, errnoText());
  if (!out.close()) fail(file, errnoText());
}

void replace(const std::filesystem::path& file, const std::filesystem::path& target,
             std::string_view bytes, std::optional<mode_t> keep) {
  const mode_t mode = keep.value_or(0666);  // a new file gets what the umask allows
  const std::filesystem::path folder = folderOf(target);
  const std::filesystem::path named =
      target.string() + ".tmp" + std::to_string(static_cast<long>(::getpid()));
  Fd out{::open(folder.c_str(), O_TMPFILE | O_WRONLY | O_CLOEXEC, mode)};
  const bool unnamed = out.fd >= 0;
  // Some file systems have no unnamed files: then a named temporary, removed on failure.
  if (!unnamed) out.fd = ::open(named.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, mode);
  if (out.fd < 0) fail(file, errnoText() + " (in " + folder.string() + ")");
  if (keep) ::fchmod(out.fd, *keep);  // an existing file keeps its permissions, umask or not
  const auto discard = [&](const std::string& why) {
    ::unlink(named.c_str());
    fail(file, why);
  };
  if (!writeAll(out.fd, bytes)) discard(errno == ENOSPC ? "disk full" : errnoText());
  if (::fsync(out.fd) != 0 && errno != EINVAL) discard(errnoText());
  if (unnamed) {
    const std::string self = "/proc/self/fd/" + std::to_string(out.fd);
    ::unlink(named.c_str());  // a leftover of a process that had this pid
    if (::linkat(AT_FDCWD, self.c_str(), AT_FDCWD, named.c_str(), AT_SYMLINK_FOLLOW) != 0)
      discard(errnoText());
  }
  if (!out.close()) discard(errnoText());
  if (::rename(named.c_str(), target.c_str()) != 0) discard(errnoText());
}

}  // namespace

void writeFileAtomically(const std::filesystem::path& file, std::string_view bytes) {
  if (file.empty()) throw InputError("cannot write: empty file name");
  const std::filesystem::path target = followLinks(file);
  mode_t mode = 0;
  switch (const Kind kind = kindOf(file, target, &mode)) {
    case Kind::Missing:
      return replace(file, target, bytes, std::nullopt);
    case Kind::Regular:
      return replace(file, target, bytes, mode);
    case Kind::Stream:
      return writeInto(file, target, bytes);
    default:
      refuse(file, kind);
  }
}

void checkWritable(const std::filesystem::path& file) {
  if (file.empty()) throw InputError("cannot write: empty file name");
  const std::filesystem::path target = followLinks(file);
  mode_t mode = 0;
  const Kind kind = kindOf(file, target, &mode);
  if (kind == Kind::Stream) {
    if (::access(target.c_str(), W_OK) != 0) fail(file, errnoText());
    return;
  }
  if (kind != Kind::Missing && kind != Kind::Regular) refuse(file, kind);
  const std::filesystem::path folder = folderOf(target);
  struct stat st {};
  if (::stat(folder.c_str(), &st) != 0 || !S_ISDIR(st.st_mode))
    fail(file, "no folder " + folder.string());
  if (::access(folder.c_str(), W_OK) != 0)
    fail(file, errnoText() + " (in " + folder.string() + ")");
}

}  // namespace pivot
