#pragma once
// For tests that drive a window with real X events (xdotool): an X server of the
// test's own, the window's process beside the test, the keyboard given to its
// window, and polling for what the window wrote.

#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include "CliRunner.h"

// In a test body or SetUp: skips without xdotool or Xvfb, or fails when CI is set.
#define OSTEON_REQUIRE_X_TOOLS()                                                                                   \
  for (const char* tool : {"xdotool", "Xvfb"})                                                                     \
    if (!::osteon::test::installed(tool)) {                                                                        \
      if (std::getenv("CI")) FAIL() << tool << " is missing (scripts/install-deps.sh installs it), and CI is set"; \
      GTEST_SKIP() << tool << " is not installed";                                                                 \
    }

namespace osteon::test {

// Polls `done` every 50 ms for up to `seconds`.
template <class Done>
bool waitFor(Done done, int seconds = 60) {
  const auto start = std::chrono::steady_clock::now();
  while (std::chrono::steady_clock::now() - start < std::chrono::seconds(seconds)) {
    if (done()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return false;
}

// An X server of the test's own, as big as the window under test. The suite's other
// window tests run beside this one; on a shared display a window of theirs mapped
// over the studio's would take its clicks. Killed when the test ends, however it ends.
class PrivateXServer {
 public:
  PrivateXServer(const std::filesystem::path& dir, int width, int height) : pid_file_(dir / "xvfb-pid.txt") {
    const std::filesystem::path number = dir / "xvfb-display.txt";
    // -displayfd: Xvfb picks a free display and writes its number once it accepts clients.
    std::system(("(Xvfb -displayfd 3 -nolisten tcp -screen 0 " + std::to_string(width) + "x" + std::to_string(height) +
                 "x24 3>" + number.string() + " >/dev/null 2>&1 & echo $! > " + pid_file_.string() + ") < /dev/null")
                    .c_str());
    const auto start = std::chrono::steady_clock::now();
    while (std::chrono::steady_clock::now() - start < std::chrono::seconds(30)) {
      std::ifstream in(number);
      std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      if (!text.empty() && text.back() == '\n') {
        display_ = ":" + text.substr(0, text.size() - 1);
        return;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
  }
  ~PrivateXServer() {
    std::string pid;
    std::ifstream(pid_file_) >> pid;
    if (!pid.empty()) std::system(("kill " + pid + " 2>/dev/null").c_str());
  }
  // ":N", or empty when the server did not start.
  const std::string& display() const { return display_; }
  // `command` run with this server as its display.
  std::string on(const std::string& command) const { return "DISPLAY=" + display_ + " " + command; }

 private:
  std::filesystem::path pid_file_;
  std::string display_;
};

inline bool installed(const std::string& tool) {
  return std::system(("command -v " + tool + " >/dev/null").c_str()) == 0;
}

// A command (osteon with its window) run beside the test, off ctest's output pipe
// (which it would otherwise hold open after a failed assertion), its output in
// DIR/out.txt and its exit code in DIR/exit.txt; killed whatever happens.
class WindowProcess {
 public:
  WindowProcess(const PrivateXServer& xserver, const std::string& command, const std::filesystem::path& dir)
      : dir_(dir) {
    const std::string d = dir.string();
    std::system(("(" + xserver.on(command) + " > " + d + "/out.txt 2>&1 & echo $! > " + d +
                 "/pid.txt; wait $!; echo $? > " + d + "/exit.txt) < /dev/null > /dev/null 2>&1 &")
                    .c_str());
  }
  ~WindowProcess() {
    std::string pid;
    std::ifstream(dir_ / "pid.txt") >> pid;
    if (!pid.empty() && !std::filesystem::exists(dir_ / "exit.txt"))
      std::system(("kill " + pid + " 2>/dev/null").c_str());
  }
  WindowProcess(const WindowProcess&) = delete;
  WindowProcess& operator=(const WindowProcess&) = delete;
  // What it printed so far, for a failure's message.
  std::string printed() const {
    std::ifstream in(dir_ / "out.txt");
    return "\nit printed: " + std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  // Its exit code once it has ended (waiting up to `seconds`), or -1.
  int exitCode(int seconds = 30) const {
    if (!waitFor([&] { return std::filesystem::exists(dir_ / "exit.txt"); }, seconds)) return -1;
    int code = -1;
    waitFor(
        [&] {
          std::ifstream(dir_ / "exit.txt") >> code;
          return code >= 0;
        },
        5);
    return code;
  }

 private:
  std::filesystem::path dir_;
};

// The window named `name` mapped and given the keyboard: without a window manager
// the keys would go to wherever the pointer is, and a window not yet mapped gets
// none. OpenSceneGraph drops the keys still queued when its window takes in the
// focus (GraphicsWindowX11 on FocusIn), which it does in its first frame after the
// focus came: keys are safe only once a key sent after the focus was handled.
// Ctrl+S is that key: harmless to repeat, and seen in the file it writes (then
// removed). The pointer rests at (x, y) in the window. Returns the window's id, or
// "" after a failure.
inline std::string takeKeyboard(const PrivateXServer& xserver, const std::string& name,
                                const std::filesystem::path& ctrl_s_writes, const WindowProcess& process, int x = 300,
                                int y = 300) {
  // xdotool dies of an X error (BadWindow) when a window it is looking at goes away
  // meanwhile (another of the program's windows closing as this one opens): search again.
  CommandResult found;
  std::string id;
  for (int attempt = 0; attempt < 5 && id.empty(); ++attempt) {
    found = run(xserver.on("timeout 30 xdotool search --sync --onlyvisible --name '" + name + "' 2>&1 | head -1"));
    const std::string first = found.output.substr(0, found.output.find('\n'));
    if (!first.empty() && first.find_first_not_of("0123456789") == std::string::npos) id = first;
  }
  if (id.empty()) {
    ADD_FAILURE() << "no window '" << name << "': " << found.output << process.printed();
    return "";
  }
  const CommandResult focused = run(xserver.on("timeout 20 xdotool windowfocus --sync " + id));
  EXPECT_EQ(focused.exit_code, 0) << focused.output;
  EXPECT_EQ(
      std::system(
          xserver.on("xdotool mousemove --window " + id + " " + std::to_string(x) + " " + std::to_string(y)).c_str()),
      0);
  // A save the window before asked for may still land: let it, and forget it, so
  // that only this window's Ctrl+S counts (a stale file once let a window that was
  // not yet taking keys pass).
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  std::filesystem::remove(ctrl_s_writes);
  bool handled = false;
  for (int attempt = 0; attempt < 10 && !handled; ++attempt) {
    EXPECT_EQ(std::system(xserver.on("xdotool key ctrl+s").c_str()), 0);
    handled = waitFor([&] { return std::filesystem::exists(ctrl_s_writes); }, 3);
  }
  if (!handled) {
    ADD_FAILURE() << "Ctrl+S in '" << name << "' wrote no " << ctrl_s_writes << process.printed();
    return "";
  }
  std::filesystem::remove(ctrl_s_writes);
  return id;
}

// A command's prefix that runs it as a user who cannot write `folder`: `nobody` when
// the test is root (who could write anywhere), else the test's user with the folder
// made read-only (restoreWrite gives it back). Its HOME and XDG_DATA_HOME are `data`,
// made and writable by all.
inline std::string asUserWhoCannotWrite(const std::filesystem::path& folder, const std::filesystem::path& data) {
  std::filesystem::create_directories(data);
  std::filesystem::permissions(data, std::filesystem::perms::all);
  const bool root = ::geteuid() == 0;
  if (!root)
    std::filesystem::permissions(folder, std::filesystem::perms::owner_write, std::filesystem::perm_options::remove);
  return std::string(root ? "setpriv --reuid=65534 --regid=65534 --clear-groups " : "") + "env HOME=" + data.string() +
         " XDG_DATA_HOME=" + data.string() + " ";
}
inline void restoreWrite(const std::filesystem::path& folder) {
  std::filesystem::permissions(folder, std::filesystem::perms::owner_all, std::filesystem::perm_options::add);
}

// The folder a program made in `data`/osteon (its user data folder), waited for;
// empty when none came.
inline std::filesystem::path userDataFolderMade(const std::filesystem::path& data) {
  std::filesystem::path made;
  waitFor([&] {
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator(data / "osteon", ec)) made = entry.path();
    return !made.empty();
  });
  return made;
}

}  // namespace osteon::test
