// SPDX-License-Identifier: MIT
#include "app/child_process.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <string_view>

#include "core/error.hpp"

extern char** environ;

namespace chutewear::app {
namespace {

// This process's environment without the MPI launcher's variables: a child (a sweep's case, the
// report) is a process of its own, never a rank of our mpirun's job (docs/mpi.md: `chutewear
// run` under mpirun with several ranks decomposes the case).
std::vector<char*> environment_without_launcher() {
  std::vector<char*> env;
  for (char** e = environ; *e != nullptr; ++e) {
    const std::string_view var(*e);
    if (!var.starts_with("OMPI_") && !var.starts_with("PMI_") && !var.starts_with("PMIX_"))
      env.push_back(*e);
  }
  env.push_back(nullptr);
  return env;
}

}  // namespace

pid_t start_child(std::vector<std::string> args, const std::string& log_path) {
  std::vector<char*> argv;
  for (std::string& arg : args) argv.push_back(arg.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (!log_path.empty()) {
    posix_spawn_file_actions_addopen(&actions, 1, log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                     0644);
    posix_spawn_file_actions_adddup2(&actions, 1, 2);
  }
  pid_t pid = 0;
  std::vector<char*> env = environment_without_launcher();
  const int failed = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), env.data());
  posix_spawn_file_actions_destroy(&actions);
  if (failed != 0)
    throw RunError(std::string(argv[0]) + ": cannot start it (" + std::strerror(failed) + ")");
  return pid;
}

std::pair<pid_t, int> wait_child(pid_t pid) {
  int status = 0;
  const pid_t done = waitpid(pid, &status, 0);
  if (done < 0) return errno == EINTR ? std::pair<pid_t, int>{0, 0} : std::pair<pid_t, int>{-1, 1};
  if (WIFEXITED(status)) return {done, WEXITSTATUS(status)};
  if (WIFSIGNALED(status)) return {done, 128 + WTERMSIG(status)};
  return {done, 1};
}

std::string own_executable() {
  std::error_code ec;
  const auto path = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) throw RunError("/proc/self/exe: cannot find the running program: " + ec.message());
  return path.string();
}

}  // namespace chutewear::app
