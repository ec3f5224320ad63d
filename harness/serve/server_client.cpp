#include "harness/serve/server_client.h"

#include "harness/core/status.h"
#include "harness/serve/server_wire.h"

#include <signal.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstdlib>
#include <cstring>
#include <string>
#include <string_view>

extern char** environ;

namespace phongcheck {
namespace {

volatile std::sig_atomic_t servedChild = 0;

// Ctrl-C and its kin go to the child's whole group (its workers too).
extern "C" void forwardSignal(int sig) {
  if (servedChild > 0) ::kill(-pid_t(servedChild), sig);
}

}  // namespace

std::optional<int> runThroughServer(int argc, char** argv) {
  const char* off = std::getenv("PHONGCHECK_NO_SERVER");
  if ((off && *off) || argc < 2) return std::nullopt;
  const std::string_view command = argv[1];
  if (command == "serve" || command == "watch") return std::nullopt;  // watch keeps warm workers of its own
  const auto path = serverSocketPath(false);
  if (path.empty()) return std::nullopt;
  const int server = connectToServer(path);
  if (server < 0) return std::nullopt;

  ServedRequest request;
  for (int i = 0; i < argc; ++i) request.arguments.emplace_back(argv[i]);
  char folder[4096];
  if (!::getcwd(folder, sizeof folder)) return ::close(server), std::nullopt;
  request.workingFolder = folder;
  for (char** e = environ; e && *e; ++e) request.environment.emplace_back(*e);
  request.umask = ::umask(0);
  ::umask(request.umask);
  // Until the child's pid comes, nothing has run: any failure runs it here.
  if (!sendRequest(server, request)) return ::close(server), std::nullopt;
  const auto pid = receiveNumber(server);
  if (!pid || *pid <= 0) return ::close(server), std::nullopt;
  servedChild = *pid;
  struct sigaction forward {};
  forward.sa_handler = forwardSignal;
  sigemptyset(&forward.sa_mask);
  for (int sig : {SIGINT, SIGTERM, SIGHUP, SIGQUIT}) ::sigaction(sig, &forward, nullptr);
  const auto status = receiveNumber(server);
  ::close(server);
  if (!status) {
    const char message[] = "phongcheck: error: the server stopped while it ran this command; run it again (PHONGCHECK_NO_SERVER=1 runs it here)\n";
    (void)!::write(2, message, sizeof message - 1);
    return int(ExitCode::InternalError);
  }
  if (WIFEXITED(*status)) return WEXITSTATUS(*status);
  if (WIFSIGNALED(*status)) {  // die of the same signal, as the command itself would have
    const int sig = WTERMSIG(*status);
    ::signal(sig, SIG_DFL);
    ::raise(sig);
    return 128 + sig;
  }
  return int(ExitCode::InternalError);
}

}  // namespace phongcheck
