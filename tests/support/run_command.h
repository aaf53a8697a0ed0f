// Running the evovox program from a test: exit code and combined output, in a scratch folder.
#pragma once
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <thread>

namespace evovox::test {

struct CommandResult {
  int exit_code = -1;
  std::string output;  // stdout and stderr
};

// Runs a shell command line.
inline CommandResult run_command(const std::string& command_line) {
  const std::string command = command_line + " 2>&1";
  CommandResult r;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buf;
  size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), pipe)) > 0) r.output.append(buf.data(), n);
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

inline CommandResult run_evovox(const std::string& args) {
  return run_command(std::string(EVOVOX_BINARY) + " " + args);
}

// What run_evovox_until saw: whether `file` appeared, whether the program ended by itself within
// 60 s of the action (else it was killed), and how it ended (a waitpid status).
struct Interrupted {
  bool reached = false, ended = false;
  int status = 0;
};

// Starts `evovox ARGS` (its output into `log`), waits until `file` exists (a first checkpoint, say)
// or 60 s have passed, does `act(pid)` and waits for the program to end, killing it after 60 s.
inline Interrupted run_evovox_until(const std::string& args, const std::filesystem::path& file,
                                    const std::function<void(pid_t)>& act, const std::string& log = "/dev/null") {
  const pid_t pid = ::fork();
  if (pid < 0) return {};
  if (pid == 0) {
    const std::string command = std::string(EVOVOX_BINARY) + " " + args + " > '" + log + "' 2>&1";
    ::execl("/bin/sh", "sh", "-c", ("exec " + command).c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  // Polls `done` (each call may consume what it sees, as waitpid does) until true or the deadline.
  const auto waited = [](std::chrono::steady_clock::time_point deadline, const std::function<bool()>& done) {
    for (;;) {
      if (done()) return true;
      if (std::chrono::steady_clock::now() >= deadline) return false;
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
  };
  Interrupted r;
  r.reached = waited(std::chrono::steady_clock::now() + std::chrono::seconds(60),
                     [&] { return std::filesystem::exists(file); });
  act(pid);
  r.ended = waited(std::chrono::steady_clock::now() + std::chrono::seconds(60),
                   [&] { return ::waitpid(pid, &r.status, WNOHANG) == pid; });
  if (!r.ended) {
    ::kill(pid, SIGKILL);
    ::waitpid(pid, &r.status, 0);
  }
  return r;
}

// What run_evovox_until_then_kill saw: whether `file` was there, and whether the kill ended the
// program (false: it had finished before).
struct Killed {
  bool reached = false, killed = false;
};

// Starts `evovox ARGS` (its output dropped) and kills it with SIGKILL once `file` exists (a first
// checkpoint, say) or after 60 s: a crash at an arbitrary moment of the work.
inline Killed run_evovox_until_then_kill(const std::string& args, const std::filesystem::path& file) {
  const Interrupted r = run_evovox_until(args, file, [](pid_t pid) { ::kill(pid, SIGKILL); });
  return {r.reached, WIFSIGNALED(r.status)};
}

// A fresh folder for one test, removed when the test ends.
struct ScratchDir {
  std::filesystem::path path;
  explicit ScratchDir(const std::string& name)
      : path(std::filesystem::temp_directory_path() / ("evovox-" + name + "-" + std::to_string(getpid()))) {
    std::filesystem::remove_all(path);
    std::filesystem::create_directories(path);
  }
  ~ScratchDir() { std::filesystem::remove_all(path); }
  std::string file(const std::string& name) const { return (path / name).string(); }
};

inline std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline std::string source_file(const std::string& relative) { return std::string(EVOVOX_SOURCE_DIR) + "/" + relative; }

}  // namespace evovox::test
