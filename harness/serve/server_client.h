// A command run by `phongcheck serve` when one is serving this build: the
// server forks a child that already has the renderer loaded (libLLVM's
// ~70 ms of relocation is paid once), and this process only passes its
// arguments, folder, environment and terminal, forwards Ctrl-C and exits
// as the child did. With no server, or PHONGCHECK_NO_SERVER set, nothing.
#pragma once

#include <optional>

namespace phongcheck {

// The exit code of the command as the server ran it; nullopt: run it here.
[[nodiscard]] std::optional<int> runThroughServer(int argc, char** argv);

}  // namespace phongcheck
