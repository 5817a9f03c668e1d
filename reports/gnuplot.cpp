#include "reports/gnuplot.hpp"

#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

namespace pneumap {

namespace fs = std::filesystem;

std::optional<std::string> find_gnuplot() {
  const char* path = std::getenv("PATH");
  if (!path) return std::nullopt;
  std::stringstream dirs(path);
  for (std::string dir; std::getline(dirs, dir, ':');) {
    if (dir.empty()) continue;
    const fs::path candidate = fs::path(dir) / "gnuplot";
    if (::access(candidate.c_str(), X_OK) == 0 && fs::is_regular_file(candidate)) return candidate.string();
  }
  return std::nullopt;
}

void run_gnuplot(const std::string& gnuplot, const std::string& folder, const std::string& script) {
  const std::string dir = fs::absolute(folder).string();
  const fs::path log = fs::path(dir) / (script + ".log");
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error("cannot start gnuplot");
  if (pid == 0) {
    // The child: gnuplot in the script's folder, its messages to the log.
    if (!std::freopen(log.c_str(), "w", stderr) || !std::freopen("/dev/null", "w", stdout)) ::_exit(126);
    if (::chdir(dir.c_str()) != 0) ::_exit(126);
    ::execl(gnuplot.c_str(), gnuplot.c_str(), script.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) throw std::runtime_error("lost the gnuplot process");
  std::ifstream in(log);
  std::stringstream messages;
  messages << in.rdbuf();
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw std::runtime_error("gnuplot failed on " + (fs::path(dir) / script).string() + " (exit " +
                             std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + "):\n" + messages.str());
  std::error_code ec;
  fs::remove(log, ec);  // nothing to say
}

std::string gnuplot_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("''") : std::string(1, c);
  return q + "'";
}

void PlotBlocks::add(const std::string& what, const std::string& rows, const std::string& clause) {
  if (rows.empty()) return;
  data += (blocks ? "\n\n# block " : "# block ") + std::to_string(blocks) + ": " + what + "\n" + rows;
  plot += (plot.empty() ? "plot \\\n" : ", \\\n") + std::string("  '") + stem + ".dat' index " +
          std::to_string(blocks) + " " + clause;
  ++blocks;
}

}  // namespace pneumap
