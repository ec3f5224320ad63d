// `phongcheck serve`: a resident process that has loaded the renderer
// plug-in (and so libOSMesa and libLLVM) once, and runs each command sent
// to it (server_client.h) in a child forked for that command alone. The
// child is the command as it would have run: its own process group, the
// caller's folder, environment, umask and terminal; its workers fork from
// it as always, so a shader that crashes or hangs one costs only that
// command. The server never makes a GL context (llvmpipe starts threads,
// and a fork after that inherits a broken one): each worker still makes
// its own.
//
// The server stops on Ctrl-C or SIGTERM (its children with it), or after
// `idleSeconds` with no command; a caller whose connection closes (killed)
// has its child's group killed.
#pragma once

#include <functional>

namespace phongcheck {

struct ServeOptions {
  double idleSeconds = 1800.0;
  // Run once the renderer is loaded and before the socket is offered:
  // what every child should inherit ready-made (the ladder's reference
  // images). Its threads must be joined when it returns: a fork copies only
  // the thread that calls it.
  std::function<void()> prepare;
};

// `command` runs in each child: the whole command line, as main() runs it.
// Returns only when it cannot start; a server that ran ends the process.
[[nodiscard]] int runServe(const ServeOptions& options, const std::function<int(int, char**)>& command);

}  // namespace phongcheck
