#include "harness/serve/command_server.h"

#include "harness/core/resident_memory.h"
#include "harness/core/status.h"
#include "harness/render/renderer.h"
#include "harness/serve/server_wire.h"

#include <fmt/format.h>

#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/signalfd.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

namespace phongcheck {
namespace {

using Clock = std::chrono::steady_clock;

struct Running {
  pid_t pid = -1;
  int connection = -1;  // the caller's: its pid was sent, its status will be
};

std::string commandLine(const std::vector<std::string>& arguments) {
  std::string s;
  for (std::size_t i = 1; i < arguments.size(); ++i) s += (i > 1 ? " " : "") + arguments[i];
  return s;
}

// In the forked child: becomes the caller's command and never returns.
[[noreturn]] void becomeCommand(ServedRequest& request, const std::vector<int>& serverFds, const std::function<int(int, char**)>& command) {
  sigset_t none;
  sigemptyset(&none);
  ::sigprocmask(SIG_SETMASK, &none, nullptr);
  for (int sig : {SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGPIPE, SIGCHLD}) ::signal(sig, SIG_DFL);
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);  // the server gone, its commands go too
  ::setpgid(0, 0);                      // Ctrl-C forwarded to the group reaches the workers
  for (int fd : serverFds) ::close(fd);
  for (int i = 0; i < 3; ++i) {
    ::dup2(request.descriptors[i], i);
    if (request.descriptors[i] > 2) ::close(request.descriptors[i]);
  }
  if (::chdir(request.workingFolder.c_str()) != 0) {
    const std::string message = "phongcheck: error: the server cannot enter " + request.workingFolder + ": " + std::strerror(errno) + "\n";
    (void)!::write(2, message.data(), message.size());
    ::_exit(int(ExitCode::InternalError));
  }
  ::umask(request.umask);
  ::clearenv();
  for (auto& variable : request.environment) ::putenv(variable.data());  // the strings live until _exit
  std::vector<char*> argv;
  for (auto& a : request.arguments) argv.push_back(a.data());
  argv.push_back(nullptr);
  const int code = command(int(request.arguments.size()), argv.data());
  std::fflush(nullptr);
  // _exit: the libraries the server loaded (libLLVM) would run their
  // static destructors here, tens of milliseconds for nothing.
  ::_exit(code);
}

}  // namespace

int runServe(const ServeOptions& options, const std::function<int(int, char**)>& command) {
  const auto path = serverSocketPath(true);
  if (path.empty()) {
    std::cerr << "phongcheck: error: serve: no private folder for its socket (XDG_RUNTIME_DIR/phongcheck or /tmp/phongcheck-UID, "
                 "mode 0700, owned by you)\n";
    return int(ExitCode::InternalError);
  }
  if (const std::string error = preloadRenderer(); !error.empty()) {
    std::cerr << "phongcheck: error: serve: " << error << "\n";
    return int(ExitCode::InternalError);
  }
  if (options.prepare) options.prepare();
  collapseIntoHugePages();  // what every child inherits, read at one touch per 2 MiB (resident_memory.h)
  sigset_t handled;
  sigemptyset(&handled);
  for (int sig : {SIGCHLD, SIGINT, SIGTERM, SIGHUP}) sigaddset(&handled, sig);
  ::sigprocmask(SIG_BLOCK, &handled, nullptr);
  const int signals = ::signalfd(-1, &handled, SFD_CLOEXEC);
  const int listening = listenAsServer(path);
  if (listening < 0 || signals < 0) {
    const bool taken = errno == EADDRINUSE;
    std::cerr << "phongcheck: " << (taken ? "serve: a server for this build already runs at " + path.string()
                                          : "error: serve: cannot listen at " + path.string() + ": " + std::strerror(errno))
              << "\n";
    return taken ? 0 : int(ExitCode::InternalError);
  }
  struct stat own {};
  ::stat(path.c_str(), &own);
  std::cerr << fmt::format("phongcheck: serving at {}; it stops after {:g} s without a command, or on Ctrl-C\n", path.string(),
                           options.idleSeconds);

  std::vector<Running> running;
  auto lastActive = Clock::now();
  bool stopping = false;
  while (!stopping) {
    std::vector<pollfd> fds{{listening, POLLIN, 0}, {signals, POLLIN, 0}};
    for (const auto& r : running) fds.push_back({r.connection, POLLIN, 0});  // readable or closed: the caller is gone
    int wait = -1;
    if (running.empty()) {
      const double left = options.idleSeconds - std::chrono::duration<double>(Clock::now() - lastActive).count();
      if (left <= 0) break;
      wait = int(std::min(left * 1000.0 + 1.0, 60000.0));
    }
    if (::poll(fds.data(), fds.size(), wait) < 0 && errno != EINTR) break;

    if (fds[1].revents & POLLIN) {
      signalfd_siginfo info{};
      if (::read(signals, &info, sizeof info) == ssize_t(sizeof info) && info.ssi_signo != SIGCHLD) stopping = true;
      int status = 0;
      for (pid_t pid; (pid = ::waitpid(-1, &status, WNOHANG)) > 0;) {
        const auto it = std::find_if(running.begin(), running.end(), [&](const Running& r) { return r.pid == pid; });
        if (it == running.end()) continue;
        (void)sendNumber(it->connection, status);
        ::close(it->connection);
        running.erase(it);
        lastActive = Clock::now();
      }
    }
    for (std::size_t i = 2; i < fds.size(); ++i) {
      if (!(fds[i].revents & (POLLIN | POLLHUP | POLLERR))) continue;
      const auto it = std::find_if(running.begin(), running.end(), [&](const Running& r) { return r.connection == fds[i].fd; });
      if (it != running.end()) ::kill(-it->pid, SIGKILL);  // its status comes with SIGCHLD
    }
    if (fds[0].revents & POLLIN) {
      const int connection = ::accept4(listening, nullptr, nullptr, SOCK_CLOEXEC);
      if (connection < 0) continue;
      ucred peer{};
      socklen_t size = sizeof peer;
      const timeval patience{2, 0};  // a caller that connects and says nothing does not stall the server
      ::setsockopt(connection, SOL_SOCKET, SO_RCVTIMEO, &patience, sizeof patience);
      auto request = ::getsockopt(connection, SOL_SOCKET, SO_PEERCRED, &peer, &size) == 0 && peer.uid == ::getuid()
                         ? receiveRequest(connection)
                         : std::nullopt;
      if (!request) {
        ::close(connection);
        continue;
      }
      std::vector<int> serverFds{listening, signals, connection};
      for (const auto& r : running) serverFds.push_back(r.connection);
      std::cerr.flush();
      const pid_t pid = ::fork();
      if (pid == 0) becomeCommand(*request, serverFds, command);
      for (int fd : request->descriptors) ::close(fd);
      if (pid < 0 || !sendNumber(connection, pid)) {  // the caller runs it itself, or is gone
        if (pid > 0) ::kill(pid, SIGKILL);
        ::close(connection);
        continue;
      }
      running.push_back({pid, connection});
      std::cerr << fmt::format("phongcheck: serving `{}` (pid {})\n", commandLine(request->arguments), pid);
    }
  }
  for (const auto& r : running) ::kill(-r.pid, SIGKILL);
  for (const auto& r : running) {
    int status = 0;
    ::waitpid(r.pid, &status, 0);
    (void)sendNumber(r.connection, status);
    ::close(r.connection);
  }
  // Removed only while it is still this server's (a new one may have taken the name).
  struct stat now {};
  if (::stat(path.c_str(), &now) == 0 && now.st_ino == own.st_ino && now.st_dev == own.st_dev) ::unlink(path.c_str());
  std::cerr << "phongcheck: serve stopped\n";
  std::fflush(nullptr);
  // As its children do: libLLVM's static destructors are tens of
  // milliseconds for nothing, and under LeakSanitizer the libraries'
  // load-time allocations would read as leaks.
  ::_exit(0);
}

}  // namespace phongcheck
