#include "client/progress_bar.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <unistd.h>

namespace foid::client {
namespace {

constexpr int kBarWidth = 30;

}  // namespace

ProgressBar::ProgressBar(std::ostream& out, bool active) : out_(out), active_(active) {}

ProgressBar::~ProgressBar() { Finish(); }

void ProgressBar::Update(double progress, const std::string& state, const std::string& message) {
  if (!active_) return;
  const double share = std::clamp(progress, 0.0, 1.0);
  const int filled = static_cast<int>(std::lround(share * kBarWidth));
  char percent[16];
  std::snprintf(percent, sizeof percent, "%3d %%", static_cast<int>(std::floor(share * 100.0)));
  std::string line = "[" + std::string(filled, '#') + std::string(kBarWidth - filled, '-') + "] " +
                     percent + "  " + state;
  if (!message.empty()) line += "  " + message;
  // Blank out what a longer previous line left behind.
  const std::size_t width = line.size();
  if (width < last_width_) line += std::string(last_width_ - width, ' ');
  last_width_ = width;
  out_ << '\r' << line << std::flush;
  drawn_ = true;
}

void ProgressBar::Finish() {
  if (active_ && drawn_) out_ << '\n' << std::flush;
  drawn_ = false;
}

bool StandardErrorIsTerminal() { return isatty(STDERR_FILENO) == 1; }

}  // namespace foid::client
