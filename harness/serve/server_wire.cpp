#include "harness/serve/server_wire.h"

#include "harness/core/descriptor_io.h"
#include "harness/core/sha256.h"

#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstdlib>
#include <cstring>

namespace phongcheck {
namespace {

namespace fs = std::filesystem;

constexpr std::uint32_t kMaxRequestBytes = 4u << 20;  // argv and environment together

std::optional<sockaddr_un> unixAddress(const fs::path& path) {
  sockaddr_un address{};
  const std::string text = path.string();
  if (text.size() >= sizeof address.sun_path) return std::nullopt;
  address.sun_family = AF_UNIX;
  std::memcpy(address.sun_path, text.c_str(), text.size() + 1);
  return address;
}

// The one message that carries descriptors: the request's length, with
// room for three of them.
struct WithDescriptors {
  std::uint32_t size = 0;
  iovec part{&size, sizeof size};
  alignas(cmsghdr) char control[CMSG_SPACE(3 * sizeof(int))] = {};
  msghdr message{};
  WithDescriptors() {
    message.msg_iov = &part;
    message.msg_iovlen = 1;
    message.msg_control = control;
    message.msg_controllen = sizeof control;
  }
  WithDescriptors(const WithDescriptors&) = delete;
};

void put(std::string& out, const std::string& s) {
  const auto n = std::uint32_t(s.size());
  out.append(reinterpret_cast<const char*>(&n), sizeof n);
  out += s;
}

std::optional<std::string> take(const std::string& in, std::size_t& at) {
  std::uint32_t n = 0;
  if (in.size() - at < sizeof n) return std::nullopt;
  std::memcpy(&n, in.data() + at, sizeof n);
  at += sizeof n;
  if (in.size() - at < n) return std::nullopt;
  std::string s = in.substr(at, n);
  at += n;
  return s;
}

// What the server's libraries were loaded under: a caller that differs gets another socket.
std::string loadEnvironment() {
  std::string out;
  for (const char* name : {"PHONGCHECK_RENDER_PLUGIN", "PHONGCHECK_IMAGE_PLUGIN", "LD_LIBRARY_PATH", "LD_PRELOAD"}) {
    const char* value = std::getenv(name);
    out += std::string(name) + "=" + (value ? value : "") + "\n";
  }
  return out;
}

}  // namespace

fs::path serverSocketPath(bool create) {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  struct stat s {};
  if (ec || ::stat(exe.c_str(), &s) != 0) return {};
  const std::string identity = exe.string() + "\n" + std::to_string(s.st_dev) + ":" + std::to_string(s.st_ino) + ":" +
                               std::to_string(s.st_size) + ":" + std::to_string(s.st_mtim.tv_sec) + "." +
                               std::to_string(s.st_mtim.tv_nsec) + "\n" + loadEnvironment();
  const char* runtime = std::getenv("XDG_RUNTIME_DIR");
  const fs::path folder = runtime && *runtime ? fs::path(runtime) / "phongcheck" : fs::temp_directory_path() / ("phongcheck-" + std::to_string(::getuid()));
  if (create && ::mkdir(folder.c_str(), 0700) != 0 && errno != EEXIST) return {};
  // Only a folder of our own that nobody else can write into.
  struct stat f {};
  if (::lstat(folder.c_str(), &f) != 0 || !S_ISDIR(f.st_mode) || f.st_uid != ::getuid() || (f.st_mode & 077) != 0) return {};
  return folder / (sha256Hex(identity).substr(0, 16) + ".sock");
}

int connectToServer(const fs::path& path) {
  const auto address = unixAddress(path);
  if (!address) return -1;
  const int fd = ::socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd < 0) return -1;
  if (::connect(fd, reinterpret_cast<const sockaddr*>(&*address), sizeof *address) != 0) {
    ::close(fd);
    return -1;
  }
  return fd;
}

int listenAsServer(const fs::path& path) {
  const auto address = unixAddress(path);
  if (!address) return errno = ENAMETOOLONG, -1;
  if (const int other = connectToServer(path); other >= 0) {
    ::close(other);
    return errno = EADDRINUSE, -1;
  }
  ::unlink(path.c_str());  // a socket left by a server that died
  const int fd = ::socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd < 0) return -1;
  if (::bind(fd, reinterpret_cast<const sockaddr*>(&*address), sizeof *address) != 0 || ::listen(fd, 16) != 0) {
    const int error = errno;
    ::close(fd);
    return errno = error, -1;
  }
  return fd;
}

bool sendRequest(int socket, const ServedRequest& request) {
  std::string body;
  put(body, request.workingFolder);
  put(body, std::to_string(request.umask));
  put(body, std::to_string(request.arguments.size()));
  for (const auto& a : request.arguments) put(body, a);
  put(body, std::to_string(request.environment.size()));
  for (const auto& e : request.environment) put(body, e);
  if (body.size() > kMaxRequestBytes) return false;
  // The length, with descriptors 0, 1 and 2 riding along; then the body.
  WithDescriptors m;
  m.size = std::uint32_t(body.size());
  cmsghdr* c = CMSG_FIRSTHDR(&m.message);
  c->cmsg_level = SOL_SOCKET;
  c->cmsg_type = SCM_RIGHTS;
  c->cmsg_len = CMSG_LEN(3 * sizeof(int));
  const int fds[3] = {0, 1, 2};
  std::memcpy(CMSG_DATA(c), fds, sizeof fds);
  ssize_t sent;
  do sent = ::sendmsg(socket, &m.message, MSG_NOSIGNAL);
  while (sent < 0 && errno == EINTR);
  return sent == ssize_t(sizeof m.size) && writeAll(socket, body.data(), body.size());
}

std::optional<ServedRequest> receiveRequest(int socket) {
  WithDescriptors m;
  ssize_t got;
  do got = ::recvmsg(socket, &m.message, MSG_CMSG_CLOEXEC);
  while (got < 0 && errno == EINTR);
  const std::uint32_t size = m.size;
  ServedRequest request;
  for (cmsghdr* c = CMSG_FIRSTHDR(&m.message); c; c = CMSG_NXTHDR(&m.message, c))
    if (c->cmsg_level == SOL_SOCKET && c->cmsg_type == SCM_RIGHTS && c->cmsg_len == CMSG_LEN(3 * sizeof(int)))
      std::memcpy(request.descriptors, CMSG_DATA(c), 3 * sizeof(int));
  const auto closeAll = [&] {
    for (int& fd : request.descriptors)
      if (fd >= 0) ::close(fd), fd = -1;
  };
  if (got != ssize_t(sizeof size) || request.descriptors[2] < 0 || size > kMaxRequestBytes) {
    closeAll();
    return std::nullopt;
  }
  std::string body(size, '\0');
  if (!readAll(socket, body.data(), body.size())) {
    closeAll();
    return std::nullopt;
  }
  std::size_t at = 0;
  const auto count = [&]() -> std::optional<std::size_t> {
    const auto s = take(body, at);
    if (!s || s->empty() || s->size() > 9 || s->find_first_not_of("0123456789") != std::string::npos) return std::nullopt;
    return std::size_t(std::stoul(*s));
  };
  const auto folder = take(body, at);
  const auto mask = count();
  const auto arguments = count();
  if (!folder || !mask || !arguments) return closeAll(), std::nullopt;
  request.workingFolder = *folder;
  request.umask = mode_t(*mask & 0777);
  for (std::size_t i = 0; i < *arguments; ++i) {
    auto a = take(body, at);
    if (!a) return closeAll(), std::nullopt;
    request.arguments.push_back(std::move(*a));
  }
  const auto variables = count();
  if (!variables || request.arguments.empty()) return closeAll(), std::nullopt;
  for (std::size_t i = 0; i < *variables; ++i) {
    auto e = take(body, at);
    if (!e) return closeAll(), std::nullopt;
    request.environment.push_back(std::move(*e));
  }
  return request;
}

bool sendNumber(int socket, int value) {
  const auto v = std::int32_t(value);
  return writeAll(socket, &v, sizeof v);
}

std::optional<int> receiveNumber(int socket) {
  std::int32_t v = 0;
  if (!readAll(socket, &v, sizeof v)) return std::nullopt;
  return int(v);
}

}  // namespace phongcheck
