#pragma once
// Test support: run the fracsph binary as a user would, and scratch directories.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

namespace fracsph::testing {

struct CliRun {
  int code = -1;       // exit code (-1 if killed by a signal)
  std::string output;  // stdout and stderr together
};

// ENV: shell variable assignments put before the command ("" for none), e.g. "A=1 B=2".
inline CliRun run_fracsph(const std::string& args, const std::string& env = "") {
  const std::string cmd = env + (env.empty() ? "" : " ") + std::string(FRACSPH_BINARY) + " " + args + " 2>&1";
  CliRun r;
  FILE* pipe = ::popen(cmd.c_str(), "r");
  if (!pipe) return r;
  char buf[4096];
  while (std::fgets(buf, sizeof buf, pipe)) r.output += buf;
  const int status = ::pclose(pipe);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

// Starts fracsph with ARGS (argv[0] first) in the background, its stderr to /dev/null; returns
// its pid (for kill -9 tests: waitpid it).
inline pid_t spawn_fracsph(const std::vector<std::string>& args) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    std::vector<char*> argv;
    std::vector<std::string> a = args;
    for (auto& s : a) argv.push_back(s.data());
    argv.push_back(nullptr);
    std::freopen("/dev/null", "w", stderr);
    ::execv(FRACSPH_BINARY, argv.data());
    ::_exit(127);
  }
  return pid;
}

// A fresh, empty directory under the system temp dir, unique to this process.
inline std::filesystem::path scratch_dir(const std::string& prefix, const std::string& name) {
  auto d = std::filesystem::temp_directory_path() / (prefix + "_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

}  // namespace fracsph::testing
