#include "riskplan/framework/plot_runner.h"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <system_error>

#ifndef RISKPLAN_SOURCE_DIR
#define RISKPLAN_SOURCE_DIR "."
#endif

extern char** environ;

namespace riskplan::experiments {
namespace {

namespace fs = std::filesystem;

// <prefix>/share/riskplan when this executable is <prefix>/bin/<name> of an installed tree; empty
// otherwise.
fs::path InstalledShareDir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return {};
  const fs::path share = exe.parent_path().parent_path() / "share" / "riskplan";
  return fs::is_directory(share / "plots", ec) ? share : fs::path();
}

const fs::path& ShareDir() {
  static const fs::path dir = InstalledShareDir();
  return dir;
}

}  // namespace

fs::path PlotsDir() {
  if (!ShareDir().empty()) return ShareDir() / "plots";
  return fs::path(RISKPLAN_SOURCE_DIR) / "experiments" / "plots";
}

std::string PlotScript(const std::string& name) { return (PlotsDir() / name).string(); }

fs::path MovingAi2DDir() {
  if (!ShareDir().empty()) return ShareDir() / "data" / "movingai" / "2d";
  return fs::path(RISKPLAN_SOURCE_DIR) / "tests" / "data" / "movingai" / "2d";
}

std::string DefaultPython() {
  std::error_code ec;
  return fs::exists("/usr/bin/python3", ec) ? "/usr/bin/python3" : "python3";
}

bool RunPython(const std::string& python, const std::string& script,
               const std::vector<std::string>& args, std::string* error) {
  std::vector<std::string> argv_text{python, script};
  argv_text.insert(argv_text.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : argv_text) argv.push_back(a.data());
  argv.push_back(nullptr);
  // The environment with MPLBACKEND=Agg (no display needed), replacing any inherited value.
  std::vector<std::string> env_text{"MPLBACKEND=Agg"};
  for (char** e = environ; e != nullptr && *e != nullptr; ++e) {
    if (std::strncmp(*e, "MPLBACKEND=", 11) != 0) env_text.emplace_back(*e);
  }
  std::vector<char*> env;
  for (std::string& e : env_text) env.push_back(e.data());
  env.push_back(nullptr);

  std::string command = python + " " + script;
  for (const std::string& a : args) command += " " + a;
  pid_t pid = 0;
  const int spawn = posix_spawnp(&pid, python.c_str(), nullptr, nullptr, argv.data(), env.data());
  if (spawn != 0) {
    if (error) *error = "cannot run " + python + ": " + std::strerror(spawn);
    return false;
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) {
      if (error) *error = command + ": " + std::strerror(errno);
      return false;
    }
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return true;
  if (error) {
    *error = command + " failed (" +
             (WIFEXITED(status) ? "exit status " + std::to_string(WEXITSTATUS(status))
                                : "signal " + std::to_string(WTERMSIG(status))) +
             ")";
  }
  return false;
}

}  // namespace riskplan::experiments
