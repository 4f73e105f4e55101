// tmprl replay RECORDING --html OUT.html: a recorded drive (tmprl navigate --record) as one
// self-contained page to watch in a browser, offline. A missing, truncated or foreign recording
// is exit 2, and no output file is left behind.
#include <filesystem>
#include <fstream>
#include <iostream>

#include "commands.hpp"
#include "replay.hpp"

namespace tmprl::cli {
namespace {

namespace fs = std::filesystem;

struct ReplayArgs {
  std::string recording, html;
};

// Writes `text` to `file` whole or not at all.
void writeWhole(const fs::path& file, const std::string& text) {
  if (file.has_parent_path()) fs::create_directories(file.parent_path());
  const fs::path part = file.string() + ".part";
  {
    std::ofstream out(part, std::ios::binary);
    out << text;
    if (!out) {
      fs::remove(part);
      throw ExitError(1, "cannot write " + part.string());
    }
  }
  fs::rename(part, file);
}

void run(const ReplayArgs& a) {
  if (a.html.empty()) throw ExitError(2, "replay: give --html OUT.html");
  const Recording r = readRecording(a.recording);
  writeWhole(a.html, replayHtml(r));
  std::cout << a.html << ": " << r.frames.size() << " frames, " << r.scans.size() << " scans, "
            << r.end.value("sim_time", 0.0) << " s simulated\n";
}

}  // namespace

void addReplayCommand(CLI::App& app) {
  auto args = std::make_shared<ReplayArgs>();
  auto* cmd = app.add_subcommand("replay", "Replay a recorded drive: an interactive page for a browser");
  cmd->add_option("recording", args->recording, "A recording (tmprl navigate --record FILE)")->required();
  cmd->add_option("--html", args->html, "Write one self-contained HTML viewer here");
  cmd->callback([args] { run(*args); });
}

}  // namespace tmprl::cli
