#include "SelfProcess.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>

extern char** environ;

namespace flowlens::cli {

namespace {

// `path`: an executable's path, or a name to look up on PATH when `searchPath`.
std::string spawnAndWait(const std::string& path, bool searchPath, const std::string& name,
                         const std::vector<std::string>& arguments,
                         const std::filesystem::path& logFile) {
  std::vector<std::string> argv{name};
  argv.insert(argv.end(), arguments.begin(), arguments.end());
  std::vector<char*> pointers;
  for (auto& a : argv) pointers.push_back(a.data());
  pointers.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, logFile.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  pid_t pid = 0;
  const int failed =
      searchPath ? posix_spawnp(&pid, path.c_str(), &actions, nullptr, pointers.data(), environ)
                 : posix_spawn(&pid, path.c_str(), &actions, nullptr, pointers.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (failed) return "could not start " + name + ": " + std::string(std::strerror(failed));
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return "lost the " + name + " process";
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return "";
  std::string why = WIFEXITED(status) ? "exit " + std::to_string(WEXITSTATUS(status))
                                      : "killed by signal " + std::to_string(WTERMSIG(status));
  // The program's own first message, when it wrote one ("flowlens-cli: ...").
  std::ifstream log(logFile);
  for (std::string line; std::getline(log, line);)
    if (line.rfind(name + ": ", 0) == 0) return why + ": " + line.substr(name.size() + 2);
  return why;
}

}  // namespace

std::string runSelf(const std::vector<std::string>& arguments,
                    const std::filesystem::path& logFile) {
  return spawnAndWait("/proc/self/exe", false, "flowlens-cli", arguments, logFile);
}

std::string runProgram(const std::string& program, const std::vector<std::string>& arguments,
                       const std::filesystem::path& logFile) {
  return spawnAndWait(program, true, program, arguments, logFile);
}

}  // namespace flowlens::cli
