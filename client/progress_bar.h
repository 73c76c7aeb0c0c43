#pragma once

#include <ostream>
#include <string>

namespace foid::client {

/// A one-line progress bar, redrawn in place ("\r"), for `foid wait` on a terminal:
///   [##########----------]  50 %  running  6 of 12 units done
/// Inactive (draws nothing) when the stream is not a terminal or JSON output was asked for.
class ProgressBar {
 public:
  ProgressBar(std::ostream& out, bool active);
  ~ProgressBar();  ///< Finish().
  void Update(double progress, const std::string& state, const std::string& message);
  /// Ends the line so that what follows starts on a fresh one.
  void Finish();

 private:
  std::ostream& out_;
  bool active_;
  bool drawn_ = false;
  std::size_t last_width_ = 0;
};

/// Whether standard error is a terminal (where the bar goes).
bool StandardErrorIsTerminal();

}  // namespace foid::client
