// What `phongcheck serve` and a command sent to it say to each other over a
// Unix socket: where the socket is, the request (argv, working folder,
// environment, umask, with the caller's stdin, stdout and stderr passed as
// descriptors) and the two answers (the child's pid, then how it ended).
//
// The socket is per user and per build: its name hashes this executable's
// identity (device, inode, size, modification time) and the variables read
// when the server loaded its libraries, so a rebuilt phongcheck, or a
// caller with another plug-in path, never reaches an old server.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <sys/types.h>
#include <vector>

namespace phongcheck {

struct ServedRequest {
  std::vector<std::string> arguments;    // argv, the program's name first
  std::string workingFolder;
  std::vector<std::string> environment;  // NAME=VALUE
  mode_t umask = 022;
  int descriptors[3] = {-1, -1, -1};     // stdin, stdout, stderr: received, the receiver's to close
};

// The socket's path for this build and environment; empty where there is no
// private folder to keep it in (one owned by someone else, or not made).
[[nodiscard]] std::filesystem::path serverSocketPath(bool create);

// A socket connected to the server at `path`, or -1 (none answers there).
[[nodiscard]] int connectToServer(const std::filesystem::path& path);
// A socket listening at `path`, or -1 with errno set (EADDRINUSE: a server answers there).
[[nodiscard]] int listenAsServer(const std::filesystem::path& path);

// Sends the request with this process's descriptors 0, 1 and 2. False: the connection failed.
[[nodiscard]] bool sendRequest(int socket, const ServedRequest& request);
[[nodiscard]] std::optional<ServedRequest> receiveRequest(int socket);

// The answers: the child's pid (for the caller's Ctrl-C), then its wait
// status. Each is one 32-bit number.
[[nodiscard]] bool sendNumber(int socket, int value);
[[nodiscard]] std::optional<int> receiveNumber(int socket);

}  // namespace phongcheck
