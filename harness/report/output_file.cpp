#include "harness/report/output_file.h"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <limits.h>
#include <optional>
#include <sys/stat.h>
#include <unistd.h>

namespace phongcheck {
namespace {

namespace fs = std::filesystem;

// What a path ends at once its symbolic links are followed.
struct Target {
  fs::path path;               // the file itself, links followed
  std::optional<struct stat> info;  // absent: not there yet
  std::string error;           // why it cannot be resolved
  bool descriptor = false;     // an open descriptor's name (/dev/stdout, /dev/fd/3): written through it
};

bool direct(const struct stat& st) { return S_ISCHR(st.st_mode) || S_ISFIFO(st.st_mode) || S_ISSOCK(st.st_mode); }
bool direct(const Target& t) { return t.descriptor || (t.info && direct(*t.info)); }

// /dev/stdout redirected to a file is that file, already open: replacing it
// would unlink what the shell is writing to. Such names are written through.
bool namesADescriptor(const fs::path& given) {
  const std::string p = given.lexically_normal().string();
  return p == "/dev/stdout" || p == "/dev/stderr" || p.rfind("/dev/fd/", 0) == 0 || p.rfind("/proc/self/fd/", 0) == 0;
}

// The path a link chain ends at (a dangling link: where its target would be).
Target followLinks(const fs::path& given) {
  Target t{given, std::nullopt, {}};
  for (int links = 0; links <= 40; ++links) {
    struct stat st {};
    if (::lstat(t.path.c_str(), &st) != 0) {
      if (errno != ENOENT) t.error = std::strerror(errno);
      return t;
    }
    if (!S_ISLNK(st.st_mode)) {
      t.info = st;
      return t;
    }
    char link[PATH_MAX];
    const ssize_t n = ::readlink(t.path.c_str(), link, sizeof link - 1);
    if (n < 0) {
      t.error = std::strerror(errno);
      return t;
    }
    const fs::path next(std::string(link, std::size_t(n)));
    t.path = next.is_absolute() ? next : t.path.parent_path() / next;
  }
  t.error = "a loop of symbolic links";
  return t;
}

// stat() first: /dev/stdout's chain ends in a magic link ("pipe:[123]")
// that only the kernel can follow, and a device is opened by the name given.
Target resolve(const fs::path& given) {
  struct stat st {};
  if (namesADescriptor(given)) {
    if (::stat(given.c_str(), &st) != 0) return {given, std::nullopt, std::strerror(errno)};
    return {given, st, {}, true};
  }
  if (::stat(given.c_str(), &st) == 0) {
    if (direct(st) || !S_ISREG(st.st_mode)) return {given, st, {}};
    return followLinks(given);  // a regular file is replaced where it really is
  }
  if (errno == ENOENT) return followLinks(given);
  return {given, std::nullopt, errno == ELOOP ? "a loop of symbolic links" : std::strerror(errno)};
}

fs::path folderOf(const fs::path& p) { return p.has_parent_path() ? p.parent_path() : fs::path("."); }

// Why a resolved target cannot be written, or empty.
std::string problemWith(const Target& t) {
  if (!t.error.empty()) return t.error;
  if (t.info) {
    if (S_ISDIR(t.info->st_mode)) return "it is a folder; give a file name";
    if (direct(t)) return ::access(t.path.c_str(), W_OK) == 0 ? "" : std::strerror(errno);
    if (!S_ISREG(t.info->st_mode)) return "not a regular file, device or pipe";
  }
  const fs::path folder = folderOf(t.path);
  struct stat st {};
  if (::stat(folder.c_str(), &st) != 0) return "its folder " + folder.string() + " does not exist; create it first";
  if (!S_ISDIR(st.st_mode)) return folder.string() + " is not a folder";
  if (::access(folder.c_str(), W_OK) != 0) return "its folder " + folder.string() + " cannot be written: " + std::strerror(errno);
  const std::string name = t.path.filename().string();
  if (name.size() > NAME_MAX) return "the file name is longer than " + std::to_string(NAME_MAX) + " bytes";
  return {};
}

// Two outputs are one file when they resolve to the same inode, or (not
// there yet) to the same name in the same folder.
std::string identity(const Target& t) {
  if (t.info) return std::to_string(t.info->st_dev) + ":" + std::to_string(t.info->st_ino);
  std::error_code ec;
  const fs::path folder = fs::weakly_canonical(fs::absolute(folderOf(t.path), ec), ec);
  return (folder / t.path.filename()).string();
}

std::string writeAll(int fd, const std::string& contents) {
  const char* data = contents.data();
  std::size_t left = contents.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, data, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      return std::strerror(errno);
    }
    data += n;
    left -= std::size_t(n);
  }
  return {};
}

std::string writeDirectly(const fs::path& target, const std::string& contents) {
  const int fd = ::open(target.c_str(), O_WRONLY | O_APPEND | O_NOCTTY | O_CLOEXEC);
  if (fd < 0) return std::strerror(errno);
  std::string why = writeAll(fd, contents);
  if (::close(fd) != 0 && why.empty()) why = std::strerror(errno);
  return why;
}

std::string writeAtomically(const fs::path& target, const std::string& contents) {
  std::string pattern = (folderOf(target) / ("." + target.filename().string() + ".XXXXXX")).string();
  const int fd = ::mkstemp(pattern.data());
  if (fd < 0) return "cannot create a file in " + folderOf(target).string() + ": " + std::strerror(errno);
  std::string why = writeAll(fd, contents);
  if (why.empty()) {
    ::fchmod(fd, 0644);
    if (::fsync(fd) != 0) why = std::strerror(errno);
  }
  if (::close(fd) != 0 && why.empty()) why = std::strerror(errno);
  if (why.empty() && std::rename(pattern.c_str(), target.c_str()) != 0) why = std::strerror(errno);
  if (!why.empty()) ::unlink(pattern.c_str());
  return why;
}

}  // namespace

std::vector<std::string> checkOutputPaths(const std::vector<OutputPath>& outputs) {
  std::vector<std::string> problems;
  std::vector<std::pair<std::string, const OutputPath*>> seen;
  for (const auto& o : outputs) {
    if (o.path.empty()) continue;
    const Target t = resolve(o.path);
    if (auto why = problemWith(t); !why.empty()) {
      problems.push_back(o.option + " " + o.path + ": " + why);
      continue;
    }
    const std::string id = identity(t);
    for (const auto& [otherId, other] : seen) {
      if (otherId == id) problems.push_back(o.option + " " + o.path + ": the same file as " + other->option + " " + other->path +
                                            "; give each output its own file");
    }
    seen.emplace_back(id, &o);
  }
  return problems;
}

bool isStandardOutput(const std::string& path) {
  struct stat out {};
  const Target t = resolve(path);
  return !path.empty() && t.info && ::fstat(STDOUT_FILENO, &out) == 0 && out.st_dev == t.info->st_dev &&
         out.st_ino == t.info->st_ino;
}

std::string removeStaleOutput(const std::string& path) {
  if (path.empty()) return {};
  const Target t = resolve(path);
  if (!t.info || !S_ISREG(t.info->st_mode) || t.descriptor) return {};
  return ::unlink(t.path.c_str()) == 0 || errno == ENOENT ? "" : "cannot remove the previous " + path + ": " + std::strerror(errno);
}

std::string writeOutputFile(const fs::path& path, const std::string& contents) {
  const Target t = resolve(path);
  std::string why = problemWith(t);
  if (why.empty()) why = direct(t) ? writeDirectly(t.path, contents) : writeAtomically(t.path, contents);
  return why.empty() ? "" : "cannot write " + path.string() + ": " + why;
}

}  // namespace phongcheck
