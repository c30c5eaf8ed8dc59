// Starts a program with its standard output captured, for tests that run the project's
// programs as processes.
#pragma once

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <string>
#include <vector>

extern char** environ;

namespace quadfuzz::test {

struct Child {
  pid_t pid = -1;
  int stdout_fd = -1;
};

inline Child spawn(std::vector<std::string> args) {
  Child c;
  int out[2];
  if (pipe(out) != 0) return c;
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_adddup2(&fa, out[1], STDOUT_FILENO);
  posix_spawn_file_actions_addclose(&fa, out[0]);
  std::vector<char*> argv;
  for (auto& a : args)
    argv.push_back(a.data());
  argv.push_back(nullptr);
  if (posix_spawn(&c.pid, argv[0], &fa, nullptr, argv.data(), environ) != 0) c.pid = -1;
  posix_spawn_file_actions_destroy(&fa);
  close(out[1]);
  c.stdout_fd = out[0];
  return c;
}

/// Reads the child's whole standard output and waits for it; exit_code is -1 unless it exited.
inline std::string finish(Child& c, int* exit_code) {
  std::string output;
  char chunk[4096];
  for (ssize_t n; (n = read(c.stdout_fd, chunk, sizeof chunk)) > 0;)
    output.append(chunk, static_cast<size_t>(n));
  close(c.stdout_fd);
  int status = 0;
  waitpid(c.pid, &status, 0);
  *exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return output;
}

}  // namespace quadfuzz::test
